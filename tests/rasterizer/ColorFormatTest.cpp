// ColorFormatTest: every ColorFormat of <rasterizer/Surface.h> — clears (every
// grid value of every channel, rounding between grid points, clamping, write
// masks), flat rectangles, row padding never touched, the destination as
// blending reads it, logic ops on the packed bits and colour write masks on
// draws. Expectations come from FormatTarget.h's own transcription of the
// layout table and the spec's conversion round(clamp(c)·(2^b − 1)).
#include "FormatTarget.h"
#include "TestHelpers.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

using namespace tessera::rast;
using namespace tessera::rast::test;

namespace {

std::string show(const Pixel& v) {
    std::ostringstream o;
    o << "(" << v[0] << ", " << v[1] << ", " << v[2] << ", " << v[3] << ")";
    return o.str();
}

/// Channel value v of the format as a float colour component (v / max).
float gridColor(unsigned v, unsigned max) { return max == 0 ? 0.0f : float(v) / float(max); }

std::array<float, 4> gridColor(const FormatSpec& s, const Pixel& v) {
    std::array<float, 4> c{0.5f, 0.5f, 0.5f, 0.5f};
    for (int ch = 0; ch < 4; ++ch)
        if (hasChannel(s, ch)) c[static_cast<std::size_t>(ch)] = gridColor(v[static_cast<std::size_t>(ch)], channelMaxOf(s, ch));
    return c;
}


/// A one-pixel scissored colour clear.
ClearParams pixelClear(int x, int y, const std::array<float, 4>& c) {
    ClearParams p;
    p.depth = false;
    p.colorValue = c;
    p.scissorTest = true;
    p.scissor = {x, y, 1, 1};
    return p;
}

const LogicOp ALL_OPS[] = {LogicOp::Clear,       LogicOp::And,  LogicOp::AndReverse, LogicOp::Copy,
                           LogicOp::AndInverted, LogicOp::Noop, LogicOp::Xor,        LogicOp::Or,
                           LogicOp::Nor,         LogicOp::Equiv, LogicOp::Invert,    LogicOp::OrReverse,
                           LogicOp::CopyInverted, LogicOp::OrInverted, LogicOp::Nand, LogicOp::Set};

/// §4.1.9 table 4.3 as bit formulas.
std::uint32_t logicExpected(LogicOp op, std::uint32_t s, std::uint32_t d) {
    switch (op) {
    case LogicOp::Clear: return 0;
    case LogicOp::And: return s & d;
    case LogicOp::AndReverse: return s & ~d;
    case LogicOp::Copy: return s;
    case LogicOp::AndInverted: return ~s & d;
    case LogicOp::Noop: return d;
    case LogicOp::Xor: return s ^ d;
    case LogicOp::Or: return s | d;
    case LogicOp::Nor: return ~(s | d);
    case LogicOp::Equiv: return ~(s ^ d);
    case LogicOp::Invert: return ~d;
    case LogicOp::OrReverse: return s | ~d;
    case LogicOp::CopyInverted: return ~s;
    case LogicOp::OrInverted: return ~s | d;
    case LogicOp::Nand: return ~(s & d);
    case LogicOp::Set: return ~0u;
    }
    return 0;
}

Mask maskOf(int bits) { return {(bits & 1) != 0, (bits & 2) != 0, (bits & 4) != 0, (bits & 8) != 0}; }

/// A random colour whose every present channel is at least `margin` (in LSBs)
/// away from a rounding boundary of the format, so round(c·max) is unambiguous.
std::array<float, 4> randomColorAwayFromTies(const FormatSpec& s, Rng& rng, double margin = 0.02) {
    for (;;) {
        std::array<float, 4> c{rng.unit(), rng.unit(), rng.unit(), rng.unit()};
        bool ok = true;
        for (int ch = 0; ch < 4; ++ch) {
            if (!hasChannel(s, ch)) continue;
            const double v = double(c[static_cast<std::size_t>(ch)]) * channelMaxOf(s, ch);
            if (std::abs(v - std::floor(v) - 0.5) < margin) ok = false;
        }
        if (ok) return c;
    }
}

std::array<double, 4> toDouble(const std::array<float, 4>& c) { return {c[0], c[1], c[2], c[3]}; }

} // namespace

// --- The test's own layout table ---------------------------------------------------

TEST_CASE("FormatTarget: the layout transcription matches hand-written words and round-trips", "[rasterizer][format]") {
    auto word16 = [](ColorFormat f, const Pixel& v) {
        std::uint8_t b[2];
        encode(formatSpec(f), b, v);
        std::uint16_t w;
        std::memcpy(&w, b, 2);
        return unsigned{w};
    };
    // Surface.h: 565 = R 15–11, G 10–5, B 4–0; 4444 = R 15–12 … A 3–0; 5551 = R 15–11, G 10–6, B 5–1, A 0.
    CHECK(word16(ColorFormat::RGB565, {31, 0, 0, 0}) == 0xF800u);
    CHECK(word16(ColorFormat::RGB565, {0, 63, 0, 0}) == 0x07E0u);
    CHECK(word16(ColorFormat::RGB565, {0, 0, 31, 0}) == 0x001Fu);
    CHECK(word16(ColorFormat::RGB565, {1, 2, 3, 0}) == 0x0843u);
    CHECK(word16(ColorFormat::RGBA4444, {1, 2, 3, 4}) == 0x1234u);
    CHECK(word16(ColorFormat::RGBA5551, {31, 0, 0, 0}) == 0xF800u);
    CHECK(word16(ColorFormat::RGBA5551, {0, 31, 0, 0}) == 0x07C0u);
    CHECK(word16(ColorFormat::RGBA5551, {0, 0, 31, 0}) == 0x003Eu);
    CHECK(word16(ColorFormat::RGBA5551, {0, 0, 0, 1}) == 0x0001u);
    CHECK(word16(ColorFormat::RGBA5551, {1, 2, 3, 1}) == ((1u << 11) | (2u << 6) | (3u << 1) | 1u));
    {
        std::uint8_t b[4] = {};
        encode(formatSpec(ColorFormat::RGBA8), b, {1, 2, 3, 4});
        CHECK((b[0] == 1 && b[1] == 2 && b[2] == 3 && b[3] == 4));
        std::uint8_t c[4] = {9, 9, 9, 9};
        encode(formatSpec(ColorFormat::RGB8), c, {1, 2, 3, 4});
        CHECK((c[0] == 1 && c[1] == 2 && c[2] == 3 && c[3] == 9)); // 3 bytes only
        std::uint8_t l[2] = {0, 9}, a[2] = {0, 9};
        encode(formatSpec(ColorFormat::L8), l, {7, 0, 0, 0});
        encode(formatSpec(ColorFormat::A8), a, {0, 0, 0, 200});
        CHECK((l[0] == 7 && l[1] == 9 && a[0] == 200 && a[1] == 9));
    }
    for (const FormatSpec& s : FORMAT_SPECS) {
        INFO(s.name);
        CHECK(s.bytes == bytesPerPixel(s.format)); // the library's declared size
        // The channels never overlap and fill the pixel's bytes (none of the
        // seven formats has unused bits).
        std::uint32_t seen = 0;
        int bits = 0;
        for (int ch = 0; ch < 4; ++ch) {
            const std::uint32_t m = maskBits(s, maskOf(1 << ch));
            CHECK((seen & m) == 0u);
            seen |= m;
            bits += channelBitCount(s, ch);
        }
        CHECK(bits == 8 * s.bytes);
        CHECK(seen == (s.bytes == 4 ? 0xFFFFFFFFu : (1u << (8 * s.bytes)) - 1u));
        // Memory → pixel → memory and word → pixel → word, for every word of the
        // 1- and 2-byte formats and random ones of the others.
        Rng rng(17);
        const std::uint32_t words = s.bytes <= 2 ? (1u << (8 * s.bytes)) : 4096u;
        for (std::uint32_t i = 0; i < words; ++i) {
            const std::uint32_t w = s.bytes <= 2 ? i : static_cast<std::uint32_t>(rng.gen()) & seen;
            std::uint8_t mem[4];
            if (s.packed16) {
                const auto w16 = static_cast<std::uint16_t>(w);
                std::memcpy(mem, &w16, 2);
            } else {
                for (int b = 0; b < s.bytes; ++b) mem[b] = static_cast<std::uint8_t>(w >> (8 * b));
            }
            const Pixel v = decode(s, mem);
            if (fromWord(s, w) != v || toWord(s, v) != w) {
                FAIL_CHECK("word " << w << " decodes to " << show(v));
                break;
            }
            std::uint8_t back[4] = {};
            encode(s, back, v);
            if (std::memcmp(back, mem, static_cast<std::size_t>(s.bytes)) != 0) {
                FAIL_CHECK("word " << w << " does not re-encode");
                break;
            }
        }
    }
    // The guard detects a write into row padding or past the last row.
    FormatTarget t(ColorFormat::RGB8, 5, 3, 4);
    CHECK(t.outsideBytesChanged() == 0u);
    t.fill({1, 2, 3, 0});
    CHECK(t.outsideBytesChanged() == 0u);
    CHECK(t.at(4, 2) == Pixel{1, 2, 3, 0});
    t.mem[t.offset(4, 1) + 3] = 0; // first padding byte of row 1
    t.mem.back() = 0;
    CHECK(t.outsideBytesChanged() == 2u);
}

// --- Clears ------------------------------------------------------------------------

TEST_CASE("ColorFormat: clearing to a grid value stores that value, between grid points the nearest",
          "[rasterizer][format]") {
    constexpr int W = 16, H = 16; // 256 pixels: every value of an 8-bit channel once
    for (ColorFormat f : ALL_FORMATS) {
        const FormatSpec& s = formatSpec(f);
        INFO(s.name);
        // Pixel i gets, per channel, grid value (i + 37·ch) mod (max + 1), so every
        // value of every channel occurs and the channels differ.
        auto gridValue = [&](int i, int ch) { return unsigned(i + 37 * ch) % (channelMaxOf(s, ch) + 1u); };
        {
            FormatTarget t(f, W, H, 3);
            frame(t, [&](Rasterizer& r) {
                for (int i = 0; i < W * H; ++i) {
                    std::array<float, 4> c{};
                    for (int ch = 0; ch < 4; ++ch)
                        c[static_cast<std::size_t>(ch)] = gridColor(gridValue(i, ch), channelMaxOf(s, ch));
                    r.clear(pixelClear(i % W, i / W, c));
                }
            });
            int bad = 0;
            for (int i = 0; i < W * H && bad < 5; ++i) {
                Pixel e{};
                for (int ch = 0; ch < 4; ++ch) e[static_cast<std::size_t>(ch)] = hasChannel(s, ch) ? gridValue(i, ch) : 0u;
                const Pixel got = t.at(i % W, i / W);
                if (got != e) {
                    ++bad;
                    FAIL_CHECK("grid clear, pixel " << i % W << "," << i / W << ": expected " << show(e) << " got "
                                                    << show(got));
                }
            }
            CHECK(t.outsideBytesChanged() == 0u);
        }
        // Between grid points: (v + f)/max rounds to v for f < 1/2, to v + 1 above.
        for (double fr : {0.25, 0.45, 0.55, 0.75}) {
            INFO("fraction " << fr);
            FormatTarget t(f, W, H, 3);
            frame(t, [&](Rasterizer& r) {
                for (int i = 0; i < W * H; ++i) {
                    std::array<float, 4> c{};
                    for (int ch = 0; ch < 4; ++ch) {
                        const unsigned m = channelMaxOf(s, ch);
                        if (m == 0) continue;
                        const unsigned v = gridValue(i, ch) % m; // v < max, so v + 1 exists
                        c[static_cast<std::size_t>(ch)] = static_cast<float>((v + fr) / m);
                    }
                    r.clear(pixelClear(i % W, i / W, c));
                }
            });
            int bad = 0;
            for (int i = 0; i < W * H && bad < 5; ++i) {
                Pixel e{};
                for (int ch = 0; ch < 4; ++ch) {
                    const unsigned m = channelMaxOf(s, ch);
                    if (m) e[static_cast<std::size_t>(ch)] = gridValue(i, ch) % m + (fr > 0.5 ? 1u : 0u);
                }
                const Pixel got = t.at(i % W, i / W);
                if (got != e) {
                    ++bad;
                    FAIL_CHECK("pixel " << i % W << "," << i / W << ": expected " << show(e) << " got " << show(got));
                }
            }
        }
        // Out-of-range clear colours clamp to [0, 1].
        FormatTarget t(f, 4, 4);
        frame(t, [&](Rasterizer& r) {
            ClearParams p;
            p.depth = false;
            p.colorValue = {-0.5f, 1.5f, 7.0f, -3.0f};
            r.clear(p);
        });
        CHECK(t.at(2, 3) == Pixel{0, channelMaxOf(s, 1), channelMaxOf(s, 2), 0});
    }
}

TEST_CASE("ColorFormat: a write-masked clear keeps the masked channels' bits", "[rasterizer][format]") {
    for (ColorFormat f : ALL_FORMATS) {
        const FormatSpec& s = formatSpec(f);
        INFO(s.name);
        Rng rng(101 + unsigned(f));
        for (int m = 0; m < 16; ++m) {
            const Mask mask = maskOf(m);
            INFO("mask R" << mask[0] << " G" << mask[1] << " B" << mask[2] << " A" << mask[3]);
            FormatTarget t(f, 9, 7, 2);
            const std::vector<Pixel> before = fillRandom(t, rng);
            const Pixel value = randomPixel(s, rng);
            frame(t, [&](Rasterizer& r) {
                ClearParams p;
                p.depth = false;
                p.colorValue = gridColor(s, value);
                p.colorWriteMask = mask;
                r.clear(p);
            });
            int bad = 0;
            for (int y = 0; y < t.height && bad < 3; ++y)
                for (int x = 0; x < t.width && bad < 3; ++x) {
                    const Pixel old = before[static_cast<std::size_t>(y * t.width + x)];
                    Pixel e{};
                    for (std::size_t ch = 0; ch < 4; ++ch) e[ch] = mask[ch] ? value[ch] : old[ch];
                    if (t.at(x, y) != e) {
                        ++bad;
                        FAIL_CHECK("pixel " << x << "," << y << ": was " << show(old) << ", expected " << show(e)
                                            << " got " << show(t.at(x, y)));
                    }
                }
            CHECK(t.outsideBytesChanged() == 0u);
            // Spelled out for the one-channel formats: L8's luminance follows R's
            // mask bit, A8's alpha A's, whatever the other three say.
            if (f == ColorFormat::L8) CHECK(t.at(4, 3)[0] == (mask[0] ? value[0] : before[3 * 9 + 4][0]));
            if (f == ColorFormat::A8) CHECK(t.at(4, 3)[3] == (mask[3] ? value[3] : before[3 * 9 + 4][3]));
        }
    }
}

// --- Draws -------------------------------------------------------------------------

TEST_CASE("ColorFormat: flat rectangles store round(c·(2^b − 1)) and touch nothing outside their pixels",
          "[rasterizer][format]") {
    constexpr int W = 13, H = 11, PAD = 5; // odd width: RGB8 rows are not word aligned
    const std::vector<float> rect = rectPositions(3, 2, 11, 9, W, H);
    for (ColorFormat f : ALL_FORMATS) {
        const FormatSpec& s = formatSpec(f);
        INFO(s.name);
        Rng rng(7 + unsigned(f));
        for (int k = 0; k < 16; ++k) {
            const std::array<float, 4> c = randomColorAwayFromTies(s, rng);
            INFO("colour " << c[0] << " " << c[1] << " " << c[2] << " " << c[3]);
            FormatTarget t(f, W, H, PAD);
            const std::vector<Pixel> before = fillRandom(t, rng);
            frame(t, [&](Rasterizer& r) {
                DrawCommand cmd = makeDraw(rect);
                setColor(cmd, c[0], c[1], c[2], c[3]);
                r.draw(cmd);
            });
            const Pixel e = convert(s, toDouble(c));
            int bad = 0;
            for (int y = 0; y < H && bad < 3; ++y)
                for (int x = 0; x < W && bad < 3; ++x) {
                    const bool in = x >= 3 && x < 11 && y >= 2 && y < 9;
                    const Pixel want = in ? e : before[static_cast<std::size_t>(y * W + x)];
                    if (t.at(x, y) != want) {
                        ++bad;
                        FAIL_CHECK("pixel " << x << "," << y << (in ? " (inside)" : " (outside)") << ": expected "
                                            << show(want) << " got " << show(t.at(x, y)));
                    }
                }
            CHECK(t.outsideBytesChanged() == 0u);
        }
        // A full-target clear and a full-target draw leave the padding alone too.
        FormatTarget t(f, W, H, PAD);
        const std::vector<float> full = rectPositions(0, 0, W, H, W, H);
        frame(t, [&](Rasterizer& r) {
            ClearParams p;
            p.depth = false;
            p.colorValue = {1, 1, 1, 1};
            r.clear(p);
            DrawCommand cmd = makeDraw(full);
            setColor(cmd, 1, 1, 1, 1);
            cmd.state.logicOpEnabled = true;
            cmd.state.logicOp = LogicOp::Set;
            r.draw(cmd);
        });
        CHECK(t.at(W - 1, H - 1) == convert(s, {1, 1, 1, 1}));
        CHECK(t.outsideBytesChanged() == 0u);
    }
}

TEST_CASE("ColorFormat: blending reads the destination as the format's table says", "[rasterizer][format]") {
    // Each case: blend state and the result per channel from the source s and the
    // destination d as read ("reads as": RGB formats (R, G, B, 1), L8 (L, L, L, 1),
    // A8 (0, 0, 0, A)). What can be observed: a stored channel's result depends
    // on its own colour channel and on the alphas only, so A8's colour 0 and
    // L8's G, B = L never reach a stored bit (no test can see them); L8's L and
    // alpha 1, RGB's alpha 1 and A8's A are what these cases check.
    struct ReadCase {
        const char* what;
        BlendFactor sc, dc, sa, da;
        double (*colour)(double s, double sA, double d, double dA);
        double (*alpha)(double sA, double dA);
        BlendEquation eq = BlendEquation::Add;
    };
    const ReadCase cases[] = {
        {"src·DST_ALPHA", BlendFactor::DstAlpha, BlendFactor::Zero, BlendFactor::DstAlpha, BlendFactor::Zero,
         [](double s, double, double, double dA) { return s * dA; }, [](double sA, double dA) { return sA * dA; }},
        {"src·(1 − DST_ALPHA) + dst", BlendFactor::OneMinusDstAlpha, BlendFactor::One, BlendFactor::OneMinusDstAlpha,
         BlendFactor::One, [](double s, double, double d, double dA) { return s * (1 - dA) + d; },
         [](double sA, double dA) { return sA * (1 - dA) + dA; }},
        {"dst·DST_COLOR", BlendFactor::Zero, BlendFactor::DstColor, BlendFactor::Zero, BlendFactor::DstColor,
         [](double, double, double d, double) { return d * d; }, [](double, double dA) { return dA * dA; }},
        {"SRC_ALPHA_SATURATE + dst", BlendFactor::SrcAlphaSaturate, BlendFactor::One, BlendFactor::SrcAlphaSaturate,
         BlendFactor::Zero, [](double s, double sA, double d, double dA) { return s * std::min(sA, 1 - dA) + d; },
         [](double sA, double) { return sA; }},
        {"REVERSE_SUBTRACT dst − src·(1 − DST_ALPHA)", BlendFactor::OneMinusDstAlpha, BlendFactor::One,
         BlendFactor::Zero, BlendFactor::One, [](double s, double, double d, double dA) { return d - s * (1 - dA); },
         [](double, double dA) { return dA; }, BlendEquation::ReverseSubtract},
    };
    const std::vector<float> quad = rectPositions(0, 0, 8, 8, 8, 8);
    for (ColorFormat f : ALL_FORMATS) {
        const FormatSpec& s = formatSpec(f);
        INFO(s.name);
        Rng rng(300 + unsigned(f));
        for (const ReadCase& rc : cases) {
            INFO(rc.what);
            for (int k = 0; k < 6; ++k) {
                const std::array<float, 4> src{rng.unit(), rng.unit(), rng.unit(), rng.unit()};
                const Pixel dst = randomPixel(s, rng);
                FormatTarget t(f, 8, 8, 1);
                t.fill(dst);
                frame(t, [&](Rasterizer& r) {
                    DrawCommand cmd = makeDraw(quad);
                    setColor(cmd, src[0], src[1], src[2], src[3]);
                    cmd.state.blend = {true, rc.sc, rc.dc, rc.sa, rc.da, rc.eq, rc.eq};
                    r.draw(cmd);
                });
                const std::array<double, 4> d = readsAs(s, dst);
                const Pixel got = t.at(5, 2);
                INFO("src " << src[0] << " " << src[1] << " " << src[2] << " " << src[3] << ", dst " << show(dst)
                            << " reads as " << d[0] << " " << d[1] << " " << d[2] << " " << d[3] << ", got "
                            << show(got));
                for (int ch = 0; ch < 4; ++ch) {
                    if (!hasChannel(s, ch)) continue;
                    const auto c = static_cast<std::size_t>(ch);
                    const double v = ch < 3 ? rc.colour(src[c], src[3], d[c], d[3]) : rc.alpha(src[3], d[3]);
                    INFO("channel " << ch << " expected " << v * channelMaxOf(s, ch));
                    CHECK(roundMatches(v, channelMaxOf(s, ch), got[c]));
                }
                CHECK(t.at(0, 0) == got);
                CHECK(t.at(7, 7) == got);
                // The table's rows spelled out, independently of readsAs().
                if (f == ColorFormat::RGB8 || f == ColorFormat::RGB565) {
                    if (rc.sc == BlendFactor::DstAlpha) // alpha reads as 1: the source colour itself
                        for (int ch = 0; ch < 3; ++ch)
                            CHECK(roundMatches(src[static_cast<std::size_t>(ch)], channelMaxOf(s, ch),
                                               got[static_cast<std::size_t>(ch)]));
                    if (rc.sc == BlendFactor::SrcAlphaSaturate) CHECK(got == dst); // f = min(As, 1 − 1) = 0
                    if (rc.sc == BlendFactor::OneMinusDstAlpha) CHECK(got == dst); // ± src·0
                }
                if (f == ColorFormat::L8) {
                    if (rc.sc == BlendFactor::DstAlpha) CHECK(roundMatches(src[0], 255, got[0]));
                    if (rc.dc == BlendFactor::DstColor) CHECK(roundMatches(dst[0] * dst[0] / 65025.0, 255, got[0]));
                }
                if (f == ColorFormat::A8 && rc.sa == BlendFactor::DstAlpha)
                    CHECK(roundMatches(src[3] * dst[3] / 255.0, 255, got[3]));
            }
        }
    }
}

TEST_CASE("ColorFormat: logic ops act on the packed bits of each format", "[rasterizer][format]") {
    constexpr int W = 16, H = 8;
    const std::vector<float> quad = rectPositions(0, 0, W, H, W, H);
    for (ColorFormat f : ALL_FORMATS) {
        const FormatSpec& s = formatSpec(f);
        INFO(s.name);
        Rng rng(500 + unsigned(f));
        for (LogicOp op : ALL_OPS) {
            INFO("op " << int(op));
            for (int k = 0; k < 3; ++k) {
                FormatTarget t(f, W, H, 3);
                const std::vector<Pixel> before = fillRandom(t, rng);
                const Pixel src = randomPixel(s, rng);
                frame(t, [&](Rasterizer& r) {
                    DrawCommand cmd = makeDraw(quad);
                    const std::array<float, 4> c = gridColor(s, src);
                    setColor(cmd, c[0], c[1], c[2], c[3]);
                    cmd.state.logicOpEnabled = true;
                    cmd.state.logicOp = op;
                    r.draw(cmd);
                });
                int bad = 0;
                for (int y = 0; y < H && bad < 3; ++y)
                    for (int x = 0; x < W && bad < 3; ++x) {
                        const Pixel old = before[static_cast<std::size_t>(y * W + x)];
                        const Pixel e = fromWord(s, logicExpected(op, toWord(s, src), toWord(s, old)) & allBits(s));
                        if (t.at(x, y) != e) {
                            ++bad;
                            FAIL_CHECK("pixel " << x << "," << y << ": src " << show(src) << " dst " << show(old)
                                                << " expected " << show(e) << " got " << show(t.at(x, y)));
                        }
                    }
                CHECK(t.outsideBytesChanged() == 0u);
            }
        }
    }
}

TEST_CASE("ColorFormat: logic ops on packed words, spelled out", "[rasterizer][format]") {
    constexpr int W = 16, H = 8;
    const std::vector<float> quad = rectPositions(0, 0, W, H, W, H);
    auto drawOne = [&](ColorFormat f, const Pixel& dst, const Pixel& src, LogicOp op) {
        FormatTarget t(f, W, H, 3);
        t.fill(dst);
        frame(t, [&](Rasterizer& r) {
            DrawCommand cmd = makeDraw(quad);
            const std::array<float, 4> c = gridColor(formatSpec(f), src);
            setColor(cmd, c[0], c[1], c[2], c[3]);
            cmd.state.logicOpEnabled = true;
            cmd.state.logicOp = op;
            r.draw(cmd);
        });
        CHECK(t.outsideBytesChanged() == 0u);
        std::uint16_t w = 0;
        if (formatSpec(f).bytes == 2) std::memcpy(&w, t.mem.data() + t.offset(6, 5), 2);
        return std::pair<Pixel, unsigned>{t.at(6, 5), w};
    };
    SECTION("XOR of RGB565 words is the XOR of the fields") {
        // src (0b10101, 0b110011, 0b00111) = 0xAE67, dst (0b01100, 0b101010, 0b11001) = 0x6559.
        const auto [px, w] = drawOne(ColorFormat::RGB565, {0x0C, 0x2A, 0x19, 0}, {0x15, 0x33, 0x07, 0}, LogicOp::Xor);
        CHECK(w == (0xAE67u ^ 0x6559u));
        CHECK(px == Pixel{0x15 ^ 0x0C, 0x33 ^ 0x2A, 0x07 ^ 0x19, 0});
    }
    SECTION("INVERT flips RGBA5551's alpha bit with the colour fields") {
        const auto [p0, w0] = drawOne(ColorFormat::RGBA5551, {3, 17, 30, 0}, {31, 31, 31, 1}, LogicOp::Invert);
        CHECK(p0 == Pixel{28, 14, 1, 1});
        CHECK(w0 == (~((3u << 11) | (17u << 6) | (30u << 1)) & 0xFFFFu));
        const auto [p1, w1] = drawOne(ColorFormat::RGBA5551, {3, 17, 30, 1}, {0, 0, 0, 0}, LogicOp::Invert);
        CHECK(p1 == Pixel{28, 14, 1, 0});
        (void)w1;
    }
    SECTION("SET sets every channel bit and nothing outside the pixel") {
        for (ColorFormat f : ALL_FORMATS) {
            const FormatSpec& s = formatSpec(f);
            INFO(s.name);
            const auto [px, w] = drawOne(f, {0, 0, 0, 0}, {0, 0, 0, 0}, LogicOp::Set);
            CHECK(px == Pixel{channelMaxOf(s, 0), channelMaxOf(s, 1), channelMaxOf(s, 2), channelMaxOf(s, 3)});
            if (s.bytes == 2) CHECK(w == 0xFFFFu);
        }
    }
}

TEST_CASE("ColorFormat: colour write masks on draws keep the masked channels' bits", "[rasterizer][format]") {
    constexpr int W = 8, H = 8;
    const std::vector<float> quad = rectPositions(0, 0, W, H, W, H);
    for (ColorFormat f : ALL_FORMATS) {
        const FormatSpec& s = formatSpec(f);
        INFO(s.name);
        Rng rng(900 + unsigned(f));
        for (int m = 0; m < 16; ++m) {
            const Mask mask = maskOf(m);
            INFO("mask R" << mask[0] << " G" << mask[1] << " B" << mask[2] << " A" << mask[3]);
            for (bool withXor : {false, true}) { // the mask applies after the logic op too
                INFO("xor " << withXor);
                FormatTarget t(f, W, H, 2);
                const std::vector<Pixel> before = fillRandom(t, rng);
                const Pixel src = randomPixel(s, rng);
                frame(t, [&](Rasterizer& r) {
                    DrawCommand cmd = makeDraw(quad);
                    const std::array<float, 4> c = gridColor(s, src);
                    setColor(cmd, c[0], c[1], c[2], c[3]);
                    cmd.state.colorWriteMask = mask;
                    cmd.state.logicOpEnabled = withXor;
                    cmd.state.logicOp = LogicOp::Xor;
                    r.draw(cmd);
                });
                int bad = 0;
                for (int y = 0; y < H && bad < 3; ++y)
                    for (int x = 0; x < W && bad < 3; ++x) {
                        const Pixel old = before[static_cast<std::size_t>(y * W + x)];
                        Pixel e{};
                        for (std::size_t ch = 0; ch < 4; ++ch)
                            e[ch] = mask[ch] ? (withXor ? src[ch] ^ old[ch] : src[ch]) : old[ch];
                        if (t.at(x, y) != e) {
                            ++bad;
                            FAIL_CHECK("pixel " << x << "," << y << ": src " << show(src) << " dst " << show(old)
                                                << " expected " << show(e) << " got " << show(t.at(x, y)));
                        }
                    }
                CHECK(t.outsideBytesChanged() == 0u);
            }
        }
    }
}
