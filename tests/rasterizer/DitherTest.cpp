// DitherTest: GL_DITHER (§4.1.8) in every ColorFormat, against the rules
// Surface.h and PipelineState.h state:
//   - with dithering a channel stores one of the two representable values
//     nearest c·max (floor or ceiling), by the ordered 4×4 Bayer threshold
//     q = floor(c·max + (B[y&3][x&3] + 1/2)/16), so a flat colour averages to
//     c·max within 1/32 over each aligned 4×4 block, and a grid colour is exact;
//   - without it, round(c·max) at every position;
//   - clears dither too (ClearParams::dither);
//   - order: blend → dither/convert → logic op.
// Colours are random from a fixed seed (FormatTarget.h's Rng), expectations are
// computed here in double from those formulas.
#include "FormatTarget.h"
#include "TestHelpers.h"

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

using namespace tessera::rast;
using namespace tessera::rast::test;

namespace {


std::string show(const std::array<float, 4>& c) {
    std::ostringstream o;
    o.precision(9);
    o << "(" << c[0] << ", " << c[1] << ", " << c[2] << ", " << c[3] << ")";
    return o.str();
}

std::array<float, 4> randomColor(Rng& rng) { return {rng.unit(), rng.unit(), rng.unit(), rng.unit()}; }

/// Checks a region of `t` stored from the exact (unquantized) channel values
/// v(x, y, ch) = value·max with dithering at absolute pixel (x, y):
///   - each value is floor(v) or ceil(v);
///   - each is floor(v + t(x, y)) for the Bayer threshold (±1 only where v + t
///     is within 1e-4 of an integer);
///   - both neighbours occur where frac(v) ∈ [0.04, 0.96] and the region holds
///     every threshold (a fraction below 1/32 or above 31/32 lies outside every
///     threshold's reach, so "both" cannot hold for every non-integer v);
///   - each aligned 4×4 block inside the region averages within 1/32 of v.
/// `value(x, y, ch)` is the exact colour in [0, 1]. Returns the number of failures.
template <class V>
int checkDithered(const FormatTarget& t, int x0, int y0, int x1, int y1, V&& value, const std::string& what) {
    const FormatSpec& s = *t.spec;
    int bad = 0;
    auto fail = [&](const std::string& msg) {
        if (bad++ < 4) FAIL_CHECK(what << ": " << msg);
    };
    for (int ch = 0; ch < 4; ++ch) {
        if (!hasChannel(s, ch)) continue;
        const unsigned max = channelMaxOf(s, ch);
        const auto c = static_cast<std::size_t>(ch);
        bool sawFloor = false, sawCeil = false, flat = true;
        double first = -1;
        for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x) {
                const double v = clamp01(value(x, y, ch)) * max;
                if (first < 0) first = v;
                if (v != first) flat = false;
                const unsigned got = t.at(x, y)[c];
                const double lo = std::floor(v), hi = std::ceil(v);
                if (double(got) != lo && double(got) != hi) {
                    std::ostringstream o;
                    o << "pixel " << x << "," << y << " ch " << ch << ": v " << v << " stored " << got
                      << ", not one of the two nearest";
                    fail(o.str());
                }
                if (!ditherMatches(v, ditherT(x, y), got)) {
                    std::ostringstream o;
                    o << "pixel " << x << "," << y << " ch " << ch << ": v " << v << " + t " << ditherT(x, y)
                      << " → expected " << std::floor(v + ditherT(x, y)) << " stored " << got;
                    fail(o.str());
                }
                if (double(got) == lo && lo != hi) sawFloor = true;
                if (double(got) == hi && lo != hi) sawCeil = true;
            }
        const double frac = first - std::floor(first);
        const bool allPhases = x1 - x0 >= 4 && y1 - y0 >= 4; // every threshold occurs
        if (flat && allPhases && frac >= 0.04 && frac <= 0.96 && !(sawFloor && sawCeil)) {
            std::ostringstream o;
            o << "ch " << ch << ": v " << first << " stored only " << (sawFloor ? "floor" : "ceil");
            fail(o.str());
        }
        // Ordered dither: each aligned 4×4 block holds every threshold once.
        for (int by = (y0 + 3) & ~3; by + 4 <= y1; by += 4)
            for (int bx = (x0 + 3) & ~3; bx + 4 <= x1; bx += 4) {
                double sum = 0, vsum = 0;
                for (int y = by; y < by + 4; ++y)
                    for (int x = bx; x < bx + 4; ++x) {
                        sum += t.at(x, y)[c];
                        vsum += clamp01(value(x, y, ch)) * max;
                    }
                if (std::abs(sum / 16 - vsum / 16) > 1.0 / 32 + 1e-4) {
                    std::ostringstream o;
                    o << "block " << bx << "," << by << " ch " << ch << ": average " << sum / 16 << " vs " << vsum / 16;
                    fail(o.str());
                }
            }
    }
    return bad;
}

/// A flat-coloured draw of the rectangle [x0, x1) × [y0, y1).
void drawRect(Rasterizer& r, const FormatTarget& t, int x0, int y0, int x1, int y1, const std::array<float, 4>& c,
              void (*configure)(DrawCommand&) = nullptr) {
    const std::vector<float> pos = rectPositions(x0, y0, x1, y1, t.width, t.height);
    DrawCommand cmd = makeDraw(pos);
    setColor(cmd, c[0], c[1], c[2], c[3]);
    cmd.state.dither = true;
    if (configure) configure(cmd);
    r.draw(cmd);
}

} // namespace

TEST_CASE("Dither: a flat colour takes the two nearest values in the Bayer pattern", "[rasterizer][dither]") {
    for (ColorFormat f : ALL_FORMATS) {
        const FormatSpec& s = formatSpec(f);
        INFO(s.name);
        Rng rng(1000 + unsigned(f));
        int bad = 0;
        for (int k = 0; k < 40 && bad == 0; ++k) {
            std::array<float, 4> c = randomColor(rng);
            if (k == 0) c = {0.5f, 0.25f, 0.75f, 0.5f}; // ties of round-to-nearest on most grids
            FormatTarget t(f, 16, 16, 3);
            frame(t, [&](Rasterizer& r) { drawRect(r, t, 0, 0, 16, 16, c); });
            bad += checkDithered(t, 0, 0, 16, 16, [&](int, int, int ch) { return double(c[static_cast<std::size_t>(ch)]); },
                                 std::string(s.name) + " colour " + show(c));
            CHECK(t.outsideBytesChanged() == 0u);
        }
        CHECK(bad == 0);
    }
}

TEST_CASE("Dither: a colour on the format's grid is stored exactly everywhere", "[rasterizer][dither]") {
    for (ColorFormat f : ALL_FORMATS) {
        const FormatSpec& s = formatSpec(f);
        INFO(s.name);
        Rng rng(2000 + unsigned(f));
        for (int k = 0; k < 12; ++k) {
            Pixel v = randomPixel(s, rng);
            if (k == 0) v = {0, 0, 0, 0};
            if (k == 1) v = {channelMaxOf(s, 0), channelMaxOf(s, 1), channelMaxOf(s, 2), channelMaxOf(s, 3)};
            std::array<float, 4> c{};
            for (int ch = 0; ch < 4; ++ch)
                if (hasChannel(s, ch))
                    c[static_cast<std::size_t>(ch)] = float(v[static_cast<std::size_t>(ch)]) / float(channelMaxOf(s, ch));
            FormatTarget t(f, 16, 16);
            frame(t, [&](Rasterizer& r) { drawRect(r, t, 0, 0, 16, 16, c); });
            int bad = 0;
            for (int y = 0; y < 16; ++y)
                for (int x = 0; x < 16; ++x)
                    if (t.at(x, y) != v && bad++ < 3) FAIL_CHECK("pixel " << x << "," << y << " colour " << show(c));
            CHECK(bad == 0);
        }
    }
}

TEST_CASE("Dither: off, every position stores round(c·max)", "[rasterizer][dither]") {
    for (ColorFormat f : ALL_FORMATS) {
        const FormatSpec& s = formatSpec(f);
        INFO(s.name);
        Rng rng(3000 + unsigned(f));
        for (int k = 0; k < 20; ++k) {
            const std::array<float, 4> c = randomColor(rng);
            FormatTarget t(f, 16, 16);
            frame(t, [&](Rasterizer& r) {
                drawRect(r, t, 0, 0, 16, 16, c, [](DrawCommand& cmd) { cmd.state.dither = false; });
            });
            int bad = 0;
            for (int y = 0; y < 16; ++y)
                for (int x = 0; x < 16; ++x)
                    for (int ch = 0; ch < 4; ++ch) {
                        if (!hasChannel(s, ch)) continue;
                        const auto i = static_cast<std::size_t>(ch);
                        if (!roundMatches(c[i], channelMaxOf(s, ch), t.at(x, y)[i]) && bad++ < 3)
                            FAIL_CHECK("pixel " << x << "," << y << " ch " << ch << " colour " << show(c) << " stored "
                                                << t.at(x, y)[i]);
                        if (t.at(x, y)[i] != t.at(0, 0)[i] && bad++ < 3)
                            FAIL_CHECK("pixel " << x << "," << y << " differs from pixel 0,0");
                    }
            CHECK(bad == 0);
        }
    }
}

TEST_CASE("Dither: off, whole images are position-independent; on, they follow the 4×4 period",
          "[rasterizer][dither]") {
    // A smooth-shaded 16×16 square with four random corner colours, drawn with its
    // top-left corner at (ox, oy) in a 32×32 target: the vertices are integers
    // and 32 a power of two, so every pixel of the square sees the same
    // interpolated colour wherever it is drawn. Undithered, the images must be
    // identical for every shift; dithered, identical for shifts by multiples of 4
    // (the matrix's period), different for others, and within 1 of undithered.
    constexpr int W = 32, N = 16;
    auto render = [&](ColorFormat f, int ox, int oy, bool dither, const std::vector<float>& colors) {
        FormatTarget t(f, W, W);
        const std::vector<float> pos = rectPositions(ox, oy, ox + N, oy + N, W, W);
        frame(t, [&](Rasterizer& r) {
            DrawCommand cmd = makeDraw(pos);
            cmd.vertices.color = {colors.data(), 4, 0};
            cmd.state.dither = dither;
            r.draw(cmd);
        });
        std::vector<Pixel> img;
        for (int y = 0; y < N; ++y)
            for (int x = 0; x < N; ++x) img.push_back(t.at(ox + x, oy + y));
        return img;
    };
    for (ColorFormat f : ALL_FORMATS) {
        const FormatSpec& s = formatSpec(f);
        INFO(s.name);
        Rng rng(4000 + unsigned(f));
        for (int k = 0; k < 3; ++k) {
            std::array<std::array<float, 4>, 4> corner{}; // TL, TR, BR, BL
            for (auto& c : corner) c = randomColor(rng);
            std::vector<float> colors; // rectPositions' vertex order: TL TR BR, TL BR BL
            for (int i : {0, 1, 2, 0, 2, 3})
                colors.insert(colors.end(), corner[static_cast<std::size_t>(i)].begin(),
                              corner[static_cast<std::size_t>(i)].end());
            const std::vector<Pixel> plain = render(f, 0, 0, false, colors);
            const std::vector<Pixel> dithered = render(f, 0, 0, true, colors);
            for (std::size_t i = 0; i < plain.size(); ++i)
                for (std::size_t ch = 0; ch < 4; ++ch)
                    if ((plain[i][ch] > dithered[i][ch] ? plain[i][ch] - dithered[i][ch]
                                                        : dithered[i][ch] - plain[i][ch]) > 1u) {
                        FAIL_CHECK("pixel " << i % N << "," << i / N << " ch " << ch << ": undithered " << plain[i][ch]
                                            << " dithered " << dithered[i][ch]);
                    }
            for (int oy = 0; oy <= 4; ++oy)
                for (int ox = 0; ox <= 4; ++ox) {
                    if (ox == 0 && oy == 0) continue;
                    INFO("shift " << ox << "," << oy);
                    CHECK(render(f, ox, oy, false, colors) == plain);
                    const bool period = ox % 4 == 0 && oy % 4 == 0;
                    if (period) CHECK(render(f, ox, oy, true, colors) == dithered);
                    else CHECK(render(f, ox, oy, true, colors) != dithered);
                }
        }
    }
}

TEST_CASE("Dither: dithered clears obey the same rules, by absolute position", "[rasterizer][dither]") {
    for (ColorFormat f : ALL_FORMATS) {
        const FormatSpec& s = formatSpec(f);
        INFO(s.name);
        Rng rng(5000 + unsigned(f));
        for (int k = 0; k < 16; ++k) {
            std::array<float, 4> c = randomColor(rng);
            if (k == 0) { // a grid colour: exact everywhere
                for (int ch = 0; ch < 4; ++ch) {
                    const unsigned m = channelMaxOf(s, ch);
                    if (m) c[static_cast<std::size_t>(ch)] = float(rng.upTo(m)) / float(m);
                }
            }
            // Full clear, then a dithered scissored clear at an unaligned origin.
            const std::array<float, 4> c2 = randomColor(rng);
            FormatTarget t(f, 21, 20, 3);
            frame(t, [&](Rasterizer& r) {
                ClearParams p;
                p.depth = false;
                p.dither = true;
                p.colorValue = c;
                r.clear(p);
                p.colorValue = c2;
                p.scissorTest = true;
                p.scissor = {5, 3, 11, 13}; // x 5..15, y 3..15
                r.clear(p);
            });
            const bool ok1 = checkDithered(t, 0, 0, 21, 3, [&](int, int, int ch) { return double(c[std::size_t(ch)]); },
                                           std::string("clear ") + show(c)) == 0 &&
                             checkDithered(t, 0, 16, 21, 20, [&](int, int, int ch) { return double(c[std::size_t(ch)]); },
                                           std::string("clear ") + show(c)) == 0;
            const bool ok2 = checkDithered(t, 5, 3, 16, 16, [&](int, int, int ch) { return double(c2[std::size_t(ch)]); },
                                           std::string("scissored clear ") + show(c2)) == 0;
            CHECK(ok1);
            CHECK(ok2);
            CHECK(t.outsideBytesChanged() == 0u);
        }
        // Without ClearParams::dither: round to nearest everywhere.
        const std::array<float, 4> c = randomColor(rng);
        FormatTarget t(f, 8, 8);
        frame(t, [&](Rasterizer& r) {
            ClearParams p;
            p.depth = false;
            p.colorValue = c;
            r.clear(p);
        });
        for (int y = 0; y < 8; ++y)
            for (int x = 0; x < 8; ++x)
                for (int ch = 0; ch < 4; ++ch)
                    if (hasChannel(s, ch) && !roundMatches(c[std::size_t(ch)], channelMaxOf(s, ch), t.at(x, y)[std::size_t(ch)]))
                        FAIL_CHECK("undithered clear, pixel " << x << "," << y << " ch " << ch);
    }
}

TEST_CASE("Dither: dithering applies to the blended colour", "[rasterizer][dither]") {
    // SRC_ALPHA, ONE_MINUS_SRC_ALPHA over a known destination: the exact blend
    // S·As + D·(1 − As) (D as the format reads it) is what gets dithered.
    for (ColorFormat f : ALL_FORMATS) {
        const FormatSpec& s = formatSpec(f);
        INFO(s.name);
        Rng rng(6000 + unsigned(f));
        for (int k = 0; k < 20; ++k) {
            const std::array<float, 4> src = randomColor(rng);
            const Pixel dst = randomPixel(s, rng);
            const std::array<double, 4> d = readsAs(s, dst);
            FormatTarget t(f, 16, 16, 1);
            t.fill(dst);
            frame(t, [&](Rasterizer& r) {
                drawRect(r, t, 0, 0, 16, 16, src, [](DrawCommand& cmd) {
                    cmd.state.blend = {true,
                                       BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha,
                                       BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha,
                                       BlendEquation::Add, BlendEquation::Add};
                });
            });
            const double a = src[3];
            const int bad = checkDithered(
                t, 0, 0, 16, 16,
                [&](int, int, int ch) { return double(src[std::size_t(ch)]) * a + d[std::size_t(ch)] * (1 - a); },
                std::string("blend of ") + show(src));
            CHECK(bad == 0);
        }
    }
}

TEST_CASE("Dither: the logic op sees the dithered value", "[rasterizer][dither]") {
    // XOR with a destination of 0 stores the dithered value itself; XOR with all
    // channel bits set stores its complement max − q.
    for (ColorFormat f : ALL_FORMATS) {
        const FormatSpec& s = formatSpec(f);
        INFO(s.name);
        Rng rng(7000 + unsigned(f));
        for (int k = 0; k < 12; ++k) {
            const std::array<float, 4> c = randomColor(rng);
            for (bool ones : {false, true}) {
                INFO("destination " << (ones ? "all ones" : "zero"));
                const Pixel full{channelMaxOf(s, 0), channelMaxOf(s, 1), channelMaxOf(s, 2), channelMaxOf(s, 3)};
                FormatTarget t(f, 16, 16, 2);
                t.fill(ones ? full : Pixel{0, 0, 0, 0});
                frame(t, [&](Rasterizer& r) {
                    drawRect(r, t, 0, 0, 16, 16, c, [](DrawCommand& cmd) {
                        cmd.state.logicOpEnabled = true;
                        cmd.state.logicOp = LogicOp::Xor;
                    });
                });
                if (ones) // undo the complement, then the dither rules apply
                    for (int y = 0; y < 16; ++y)
                        for (int x = 0; x < 16; ++x) {
                            Pixel v = t.at(x, y);
                            for (std::size_t ch = 0; ch < 4; ++ch) v[ch] = full[ch] - v[ch];
                            t.set(x, y, v);
                        }
                const int bad = checkDithered(t, 0, 0, 16, 16, [&](int, int, int ch) { return double(c[std::size_t(ch)]); },
                                              std::string("xor ") + show(c));
                CHECK(bad == 0);
                CHECK(t.outsideBytesChanged() == 0u);
            }
        }
    }
}
