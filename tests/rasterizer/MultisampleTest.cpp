// MultisampleTest: four samples per pixel (Surface.h) and the multisample
// fragment operations (GLES 1.1 §3.2, §4.1.3).
//
// Expectations are independent of the library: sample s of a pixel is covered
// exactly when the reference rasterizer's ownsPixel() (tests/support, int64,
// top-left rule) says the pixel centre is owned by the triangle moved by minus
// the sample's offset from the centre — the offsets are the ones Surface.h
// documents, restated here; depth per sample is the reference's screen-linear
// depth there. Coverage operations are checked against their definitions:
// round(4·v) samples, first ones first, inverted on request.
#include "TestHelpers.h"
#include "support/ReferenceRasterizer.h"

#include <rasterizer/Rasterizer.h>
#include <rasterizer/Resolve.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <random>
#include <stdexcept>
#include <vector>

using namespace tessera::rast;
using tessera::test::FixedPoint;

namespace {

constexpr int N = 32;        // power of two: window positions map to clip space exactly
constexpr int S = 4;
// Surface.h: s0 (0.375, 0.125), s1 (0.875, 0.375), s2 (0.125, 0.625), s3 (0.625, 0.875)
// from the pixel's corner, i.e. these offsets from its centre in 1/256 pixel.
constexpr int OFFSET_X[S] = {-32, 96, -96, 32};
constexpr int OFFSET_Y[S] = {-96, -32, 32, 96};

struct MsTarget {
    int samples;
    std::vector<std::uint8_t> color;
    std::vector<float> depth;
    std::vector<std::uint32_t> depthStencil;
    bool stencil;

    explicit MsTarget(int n = S, bool withStencil = false)
        : samples(n), color(static_cast<std::size_t>(N * N * n * 4), 0),
          depth(static_cast<std::size_t>(N * N * n), 1.0f),
          depthStencil(static_cast<std::size_t>(N * N * n), 0xFFFFFF00u), stencil(withStencil) {}

    Surfaces surfaces() {
        Surfaces s;
        s.width = s.height = N;
        s.samples = samples;
        s.color = {color.data(), static_cast<std::size_t>(N * samples * 4), ColorFormat::RGBA8};
        if (stencil) s.depth = {depthStencil.data(), static_cast<std::size_t>(N * samples), DepthFormat::D24S8};
        else s.depth = {depth.data(), static_cast<std::size_t>(N * samples), DepthFormat::D32F};
        return s;
    }
    std::uint8_t at(int x, int y, int smp, int ch = 0) const {
        return color[static_cast<std::size_t>(((y * N + x) * samples + smp) * 4 + ch)];
    }
    float depthAt(int x, int y, int smp) const { return depth[static_cast<std::size_t>((y * N + x) * samples + smp)]; }
    std::uint8_t stencilAt(int x, int y, int smp) const {
        return static_cast<std::uint8_t>(depthStencil[static_cast<std::size_t>((y * N + x) * samples + smp)] & 0xFFu);
    }
};

Viewport fullViewport() {
    Viewport v;
    v.width = v.height = N;
    return v;
}

/// Clip-space positions of fixed-point window vertices (exact: multiples of
/// 1/256 in a 32-pixel viewport), at depths z (NDC).
std::vector<float> clipOf(const std::vector<FixedPoint>& v, const std::vector<float>& z) {
    std::vector<float> pos;
    for (std::size_t i = 0; i < v.size(); ++i) {
        const auto c = tessera::test::windowToClip(static_cast<double>(v[i].x) / 256.0,
                                                   static_cast<double>(v[i].y) / 256.0, fullViewport(), z[i]);
        pos.insert(pos.end(), c.begin(), c.end());
    }
    return pos;
}

FixedPoint shifted(FixedPoint p, int smp) { return {p.x - OFFSET_X[smp], p.y - OFFSET_Y[smp]}; }

void renderOnce(MsTarget& t, const DrawCommand& cmd, const ClearParams* clear = nullptr) {
    Rasterizer rast(0);
    rast.beginFrame(t.surfaces(), fullViewport());
    if (clear) rast.clear(*clear);
    rast.draw(cmd);
    rast.finish();
}

DrawCommand flatDraw(const std::vector<float>& pos) {
    DrawCommand cmd = tessera::test::makeDraw(pos);
    cmd.uniforms.color = {1, 1, 1, 1};
    return cmd;
}

} // namespace

TEST_CASE("Multisample: each sample's coverage and depth are the reference's at that sample", "[rasterizer][multisample]") {
    std::mt19937 rng(404);
    std::uniform_int_distribution<std::int64_t> coord(-4 * 256, 36 * 256);
    std::uniform_real_distribution<float> depth(-0.9f, 0.9f);
    long samplesCovered = 0;
    for (int trial = 0; trial < 150; ++trial) {
        const std::vector<FixedPoint> v = {{coord(rng), coord(rng)}, {coord(rng), coord(rng)}, {coord(rng), coord(rng)}};
        const std::vector<float> z = {depth(rng), depth(rng), depth(rng)};
        const std::vector<float> pos = clipOf(v, z);
        DrawCommand cmd = flatDraw(pos);
        cmd.state.depthWrite = true; // test off, write on (M3G): every covered sample stores its depth
        MsTarget t;
        renderOnce(t, cmd);
        tessera::test::WindowVertex w[3];
        for (int i = 0; i < 3; ++i)
            w[i] = tessera::test::clipToWindow({pos[4 * i], pos[4 * i + 1], pos[4 * i + 2], pos[4 * i + 3]}, fullViewport());
        for (int y = 0; y < N; ++y)
            for (int x = 0; x < N; ++x)
                for (int smp = 0; smp < S; ++smp) {
                    const bool owned = tessera::test::ownsPixel(shifted(v[0], smp), shifted(v[1], smp),
                                                                shifted(v[2], smp), x, y);
                    INFO("trial " << trial << " pixel " << x << "," << y << " sample " << smp);
                    REQUIRE((t.at(x, y, smp) == 255) == owned);
                    if (!owned) continue;
                    ++samplesCovered;
                    tessera::test::WindowVertex ws[3];
                    for (int i = 0; i < 3; ++i) ws[i] = {shifted(w[i].p, smp), w[i].z, w[i].invW};
                    REQUIRE(t.depthAt(x, y, smp) == Approx(tessera::test::depthAt(ws[0], ws[1], ws[2], x, y)).margin(1e-6));
                }
    }
    CHECK(samplesCovered > 10000); // the trials are not degenerate
}

TEST_CASE("Multisample: a fan covers every sample inside it exactly once", "[rasterizer][multisample]") {
    // 12 triangles around an interior point, vertices on the 1/256 grid;
    // stencil INCR counts how many own each sample.
    const FixedPoint centre{16 * 256 + 37, 15 * 256 + 101};
    std::vector<FixedPoint> ring;
    for (int i = 0; i < 12; ++i) {
        const double a = 6.283185307179586 * i / 12.0;
        ring.push_back({centre.x + static_cast<std::int64_t>(3000 * std::cos(a)),
                        centre.y + static_cast<std::int64_t>(3000 * std::sin(a))});
    }
    std::vector<FixedPoint> v;
    for (int i = 0; i < 12; ++i) v.insert(v.end(), {centre, ring[static_cast<std::size_t>(i)], ring[static_cast<std::size_t>((i + 1) % 12)]});
    const std::vector<float> pos = clipOf(v, std::vector<float>(v.size(), 0.0f));
    DrawCommand cmd = flatDraw(pos);
    cmd.state.stencil.enabled = true;
    cmd.state.stencil.front.depthPass = cmd.state.stencil.back.depthPass = StencilOp::Incr;
    MsTarget t(S, true);
    ClearParams clear;
    clear.stencil = true;
    renderOnce(t, cmd, &clear);
    long inside = 0;
    for (int y = 0; y < N; ++y)
        for (int x = 0; x < N; ++x)
            for (int smp = 0; smp < S; ++smp) {
                int owners = 0;
                for (std::size_t k = 0; k < v.size(); k += 3)
                    owners += tessera::test::ownsPixel(shifted(v[k], smp), shifted(v[k + 1], smp), shifted(v[k + 2], smp), x, y);
                INFO("pixel " << x << "," << y << " sample " << smp);
                REQUIRE(owners <= 1);
                REQUIRE(t.stencilAt(x, y, smp) == owners);
                inside += owners;
            }
    CHECK(inside > 1000);
}

TEST_CASE("Multisample: alpha-to-coverage, sample coverage and alpha-to-one", "[rasterizer][multisample]") {
    const std::vector<float> pos = tessera::rast::test::rectPositions(0, 0, N, N, N, N);
    auto samplesWritten = [&](DrawCommand cmd, int x, int y, MsTarget& t) {
        renderOnce(t, cmd);
        unsigned m = 0;
        for (int smp = 0; smp < S; ++smp)
            if (t.at(x, y, smp, 0) == 255) m |= 1u << smp;
        return m;
    };
    SECTION("alpha-to-coverage keeps round(4·alpha) samples, the first ones") {
        for (float a : {0.0f, 0.1f, 0.2f, 0.3f, 0.5f, 0.62f, 0.8f, 0.9f, 1.0f}) {
            DrawCommand cmd = flatDraw(pos);
            cmd.uniforms.color = {1, 1, 1, a};
            cmd.state.sampleAlphaToCoverage = true;
            MsTarget t;
            const int n = static_cast<int>(a * 4.0f + 0.5f);
            INFO("alpha " << a);
            CHECK(samplesWritten(cmd, 5, 7, t) == (1u << n) - 1u);
            if (n > 0) CHECK(t.at(5, 7, 0, 3) == static_cast<int>(a * 255.0f + 0.5f)); // alpha itself kept
        }
    }
    SECTION("alpha-to-one sets the stored alpha to 1 after coverage was taken from it") {
        DrawCommand cmd = flatDraw(pos);
        cmd.uniforms.color = {1, 1, 1, 0.5f};
        cmd.state.sampleAlphaToCoverage = true;
        cmd.state.sampleAlphaToOne = true;
        MsTarget t;
        CHECK(samplesWritten(cmd, 3, 3, t) == 0x3u);
        CHECK(t.at(3, 3, 0, 3) == 255);
        CHECK(t.at(3, 3, 1, 3) == 255);
    }
    SECTION("sample coverage value and invert") {
        for (float v : {0.0f, 0.25f, 0.4f, 0.75f, 1.0f})
            for (bool invert : {false, true}) {
                DrawCommand cmd = flatDraw(pos);
                cmd.state.sampleCoverage = true;
                cmd.uniforms.sampleCoverageValue = v;
                cmd.uniforms.sampleCoverageInvert = invert;
                MsTarget t;
                const unsigned first = (1u << static_cast<int>(v * 4.0f + 0.5f)) - 1u;
                INFO("value " << v << " invert " << invert);
                CHECK(samplesWritten(cmd, 9, 2, t) == (invert ? ~first & 0xFu : first));
            }
    }
    SECTION("alpha-to-coverage and sample coverage combine by AND") {
        DrawCommand cmd = flatDraw(pos);
        cmd.uniforms.color = {1, 1, 1, 0.75f};      // s0 s1 s2
        cmd.state.sampleAlphaToCoverage = true;
        cmd.state.sampleCoverage = true;
        cmd.uniforms.sampleCoverageValue = 0.5f;    // s0 s1, inverted: s2 s3
        cmd.uniforms.sampleCoverageInvert = true;
        MsTarget t;
        CHECK(samplesWritten(cmd, 0, 0, t) == 0x4u);
    }
    SECTION("GL_MULTISAMPLE off: the centre covers all samples and the coverage operations are off") {
        // Pixel 10's centre (10.5) is inside, its samples at x or y = 10.875 are not.
        const std::vector<float> part = tessera::rast::test::rectPositions(0, 0, 10.625, 10.625, N, N);
        DrawCommand cmd = flatDraw(part);
        cmd.uniforms.color = {1, 1, 1, 0.25f};
        cmd.state.multisample = false;
        cmd.state.sampleAlphaToCoverage = true;
        MsTarget t;
        CHECK(samplesWritten(cmd, 10, 10, t) == 0xFu);
        MsTarget t2;
        CHECK(samplesWritten(cmd, 11, 5, t2) == 0x0u);
        cmd.state.multisample = true; // per sample: s0 (10.375, 10.125) alone is inside
        cmd.state.sampleAlphaToCoverage = false;
        MsTarget t3;
        CHECK(samplesWritten(cmd, 10, 10, t3) == 0x1u);
    }
    SECTION("one sample per pixel: the coverage operations do nothing") {
        MsTarget t(1);
        DrawCommand cmd = flatDraw(pos);
        cmd.uniforms.color = {1, 1, 1, 0.25f};
        cmd.state.sampleAlphaToCoverage = true;
        cmd.state.sampleAlphaToOne = true;
        cmd.state.sampleCoverage = true;
        cmd.uniforms.sampleCoverageValue = 0.0f;
        renderOnce(t, cmd);
        CHECK(t.at(4, 4, 0, 0) == 255);
        CHECK(t.at(4, 4, 0, 3) == 64);
    }
}

TEST_CASE("Multisample: clears write every sample; bad sample counts are refused", "[rasterizer][multisample]") {
    MsTarget t(S, true);
    Rasterizer rast(0);
    rast.beginFrame(t.surfaces(), fullViewport());
    ClearParams clear;
    clear.colorValue = {0.2f, 0.4f, 0.6f, 0.8f};
    clear.depthValue = 0.5f;
    clear.stencil = true;
    clear.stencilValue = 9;
    rast.clear(clear);
    rast.finish();
    for (int smp = 0; smp < S; ++smp) {
        CHECK(t.at(N - 1, N - 1, smp, 0) == 51);
        CHECK(t.at(0, 0, smp, 3) == 204);
        CHECK(t.stencilAt(N - 1, 0, smp) == 9);
        CHECK((t.depthStencil[static_cast<std::size_t>(smp)] >> 8) == 8388608u); // round(0.5·(2^24 − 1))
    }
    Surfaces bad = t.surfaces();
    bad.samples = 2;
    CHECK_THROWS_AS(rast.beginFrame(bad, fullViewport()), std::invalid_argument);
}

TEST_CASE("Multisample: resolve averages the samples per channel, (sum + 2) / 4", "[rasterizer][multisample]") {
    for (ColorFormat f : {ColorFormat::RGBA8, ColorFormat::RGB565, ColorFormat::RGBA4444, ColorFormat::L8}) {
        const int bpp = bytesPerPixel(f);
        std::vector<std::uint8_t> ms(static_cast<std::size_t>(2 * 1 * S * bpp)), out(static_cast<std::size_t>(2 * bpp));
        std::mt19937 rng(static_cast<std::uint32_t>(f) + 1);
        for (auto& b : ms) b = static_cast<std::uint8_t>(rng());
        Surfaces s;
        s.width = 2;
        s.height = 1;
        s.samples = S;
        s.color = {ms.data(), static_cast<std::size_t>(2 * S * bpp), f};
        resolveSamples(s, {out.data(), static_cast<std::size_t>(2 * bpp), f});
        // Channel fields per format (Surface.h), restated: {shift, bits}.
        struct Field { int shift, bits; };
        std::vector<Field> fields;
        switch (f) {
        case ColorFormat::RGBA8: fields = {{0, 8}, {8, 8}, {16, 8}, {24, 8}}; break;
        case ColorFormat::RGB565: fields = {{11, 5}, {5, 6}, {0, 5}}; break;
        case ColorFormat::RGBA4444: fields = {{12, 4}, {8, 4}, {4, 4}, {0, 4}}; break;
        default: fields = {{0, 8}}; break;
        }
        auto word = [&](const std::uint8_t* p) {
            std::uint32_t w = 0;
            if (bpp == 2) {
                std::uint16_t h;
                std::memcpy(&h, p, 2);
                return std::uint32_t{h};
            }
            for (int i = 0; i < bpp; ++i) w |= std::uint32_t{p[i]} << (8 * i);
            return w;
        };
        for (int x = 0; x < 2; ++x) {
            const std::uint32_t got = word(out.data() + x * bpp);
            for (const Field& fd : fields) {
                const std::uint32_t m = (1u << fd.bits) - 1u;
                std::uint32_t sum = 0;
                for (int smp = 0; smp < S; ++smp) sum += (word(ms.data() + (x * S + smp) * bpp) >> fd.shift) & m;
                INFO("format " << int(f) << " pixel " << x << " field at " << fd.shift);
                CHECK(((got >> fd.shift) & m) == (sum + 2) / 4);
            }
        }
    }
}
