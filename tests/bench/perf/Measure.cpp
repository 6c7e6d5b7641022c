// Timing and image checks of tessera-bench-perf (see Measure.h).
#include "perf/Measure.h"

#include "BenchUtil.h"

#include <engine/Image2D.h>
#include <loaders/ImageIO.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace tessera::bench::perf {
namespace {

rast::RasterizerOptions withThreads(int threads) {
    rast::RasterizerOptions o;
    o.threads = threads;
    return o;
}

/// One Tessera frame of `ops` into `t`; returns its time in ms.
double tesseraFrame(rast::Rasterizer& r, TargetImage& t, const std::vector<Operation>& ops) {
    rast::Viewport full;
    full.width = t.width;
    full.height = t.height;
    const rast::Surfaces surfaces = t.surfaces();
    const double t0 = nowMs();
    r.beginFrame(surfaces, full);
    for (const Operation& op : ops) {
        if (const auto* v = std::get_if<rast::Viewport>(&op))
            r.setViewport(*v);
        else if (const auto* c = std::get_if<rast::ClearParams>(&op))
            r.clear(*c);
        else
            r.draw(std::get<rast::DrawCommand>(op));
    }
    r.finish();
    return nowMs() - t0;
}

/// The first colour clear's value as the 8-bit channels it stores.
std::array<int, 4> clearColour(const std::vector<Operation>& ops) {
    for (const Operation& op : ops)
        if (const auto* c = std::get_if<rast::ClearParams>(&op); c && c->color) {
            std::array<int, 4> out{};
            for (std::size_t k = 0; k < 4; ++k)
                out[k] = static_cast<int>(std::lround(std::clamp(c->colorValue[k], 0.0f, 1.0f) * 255.0f));
            return out;
        }
    return {-1, -1, -1, -1}; // no clear: every pixel counts as covered
}

double coverage(const TargetImage& t, const std::array<int, 4>& clear) {
    std::size_t covered = 0;
    for (int y = 0; y < t.height; ++y)
        for (int x = 0; x < t.width; ++x) {
            const auto c = t.rgba8(x, y);
            for (std::size_t k = 0; k < 3; ++k)
                if (c[k] != clear[k]) {
                    ++covered;
                    break;
                }
        }
    return static_cast<double>(covered) / static_cast<double>(t.pixelCount());
}

ImageDiff difference(const TargetImage& a, const TargetImage& b) {
    ImageDiff d;
    double sum = 0;
    std::size_t over = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const auto p = a.rgba8(x, y), q = b.rgba8(x, y);
            int worst = 0;
            for (std::size_t k = 0; k < 4; ++k) {
                const int e = std::abs(int(p[k]) - int(q[k]));
                worst = std::max(worst, e);
                sum += e;
            }
            d.maxAbs = std::max(d.maxAbs, worst);
            over += worst > 8 ? 1 : 0;
        }
    const auto n = static_cast<double>(a.pixelCount());
    d.meanAbs = sum / (4 * n);
    d.over8 = static_cast<double>(over) / n;
    return d;
}

template <class T> bool sameBytes(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

void writePng(const TargetImage& t, const std::filesystem::path& file) {
    std::vector<std::uint8_t> rgba;
    rgba.reserve(t.pixelCount() * 4);
    for (int y = 0; y < t.height; ++y)
        for (int x = 0; x < t.width; ++x) {
            const auto p = t.rgba8(x, y);
            rgba.insert(rgba.end(), {p[0], p[1], p[2], 255}); // opaque, to be seen as drawn
        }
    loaders::writeImage(Image2D(Image2D::RGBA, t.width, t.height, std::move(rgba)), file);
}

bool samePlanes(const TargetImage& a, const TargetImage& b) {
    return sameBytes(a.color, b.color) && sameBytes(a.depth16, b.depth16) &&
           sameBytes(a.depth24s8, b.depth24s8) && sameBytes(a.depth32f, b.depth32f) &&
           sameBytes(a.stencil8, b.stencil8);
}

} // namespace

Bench::Bench(test::mesa::MesaReference& mesa, int warmup, int frames, double minTimedMs)
    : mesa_(mesa), warmup_(warmup), frames_(frames), minTimedMs_(minTimedMs), two_(withThreads(2)),
      one_(withThreads(1)) {}

int Bench::timedFrames(double fastestMs) const {
    constexpr int MAX_FRAMES = 200;
    if (minTimedMs_ <= 0 || fastestMs <= 0) return frames_;
    const double wanted = std::ceil(minTimedMs_ / fastestMs);
    return std::max(frames_, static_cast<int>(std::min<double>(wanted, MAX_FRAMES)));
}

Measurement Bench::compare(const Workload& w) {
    Measurement m;
    TargetImage ours = w.target.make(), theirs = w.target.make();
    bool mesaRuns = true;
    try {
        mesa_.beginFrames(theirs, w.operations); // also llvmpipe's first (compiling) frame
    } catch (const std::invalid_argument& e) {
        m.mesaError = e.what();
        mesaRuns = false;
    }
    // One round: a frame of each. Alternate which renderer goes first, so neither
    // always runs on caches (or a clock) the other left behind.
    double oursMs = 0, mesaMs = 0;
    auto round = [&](int f) {
        auto mesaFrame = [&] {
            const double t0 = nowMs();
            mesa_.drawFrame();
            mesaMs = nowMs() - t0;
        };
        if (mesaRuns && f % 2 == 1) mesaFrame();
        oursMs = tesseraFrame(two_, ours, w.operations);
        if (mesaRuns && f % 2 == 0) mesaFrame();
    };
    for (int f = 0; f < warmup_; ++f)
        round(f);
    const int n = timedFrames(mesaRuns ? std::min(oursMs, mesaMs) : oursMs);
    for (int f = 0; f < n; ++f) {
        round(warmup_ + f);
        m.tesseraMs.push_back(oursMs);
        if (mesaRuns) m.mesaMs.push_back(mesaMs);
    }
    m.tessera = median(m.tesseraMs);
    m.mesa = median(m.mesaMs);
    m.stats = two_.stats();
    for (const rast::ProgramStats& p : two_.programStats())
        if (p.draws > 0) m.programs.push_back(p); // programStats() lists earlier frames' programs too
    m.coverage = coverage(ours, clearColour(w.operations));
    if (mesaRuns) {
        mesa_.endFrames(theirs);
        m.diff = difference(ours, theirs);
    }
    if (!imageDir_.empty()) {
        std::filesystem::create_directories(imageDir_);
        writePng(ours, imageDir_ / (w.id + "-tessera.png"));
        if (mesaRuns) writePng(theirs, imageDir_ / (w.id + "-llvmpipe.png"));
    }
    if (!w.engineImage.empty()) m.matchesEngine = ours.color == w.engineImage;
    return m;
}

ThreadScaling Bench::scaling(const Workload& w) {
    ThreadScaling s;
    TargetImage a = w.target.make(), b = w.target.make();
    std::vector<double> one, two;
    double t1 = 0, t2 = 0;
    auto round = [&](int f) {
        if (f % 2 == 0) t1 = tesseraFrame(one_, a, w.operations);
        t2 = tesseraFrame(two_, b, w.operations);
        if (f % 2 == 1) t1 = tesseraFrame(one_, a, w.operations);
    };
    for (int f = 0; f < warmup_; ++f)
        round(f);
    const int n = timedFrames(t2);
    for (int f = 0; f < n; ++f) {
        round(warmup_ + f);
        one.push_back(t1);
        two.push_back(t2);
    }
    s.oneMs = median(one);
    s.twoMs = median(two);
    s.identical = samePlanes(a, b);
    return s;
}

} // namespace tessera::bench::perf
