// FormatTarget: an owned colour plane in any ColorFormat, for the colour format,
// dither and blend-table tests, with a guard byte pattern in the row padding and
// after the last row so a test can prove the rasterizer never wrote outside the
// pixels.
//
// The layout is this file's own transcription of the table in
// <rasterizer/Surface.h>, not the library's (src/format/ColorPixel.h is not
// included, nor copied): the byte formats name the byte each channel is stored
// in, the packed 16-bit formats the bit range hi..lo of each field of the native
// uint16 word (GL_UNSIGNED_SHORT_5_6_5, _4_4_4_4, _5_5_5_1). FormatTest's round
// trip test checks the transcription against hand-written words.
//
// Also: the spec's conversion to a channel's grid (round(clamp(c)·(2^b − 1))),
// what the destination "reads as" for blending, and a seeded generator whose
// output does not depend on the standard library's distributions.
#pragma once

#include <rasterizer/Rasterizer.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

namespace tessera::rast::test {

/// One row of Surface.h's table.
struct FormatSpec {
    ColorFormat format;
    const char* name;
    int bytes;
    bool packed16;  ///< a native uint16 word of fields; else one byte per channel
    int byteOf[4];  ///< byte formats: byte index of R, G, B, A; -1 = absent
    int hi[4];      ///< packed formats: highest bit of the field; -1 = absent
    int lo[4];      ///< packed formats: lowest bit of the field
    bool luminance; ///< L8: one byte L, written from R, read as (L, L, L, 1)
};

inline constexpr FormatSpec FORMAT_SPECS[] = {
    // format               name        bytes packed  byteOf R G B A       hi R G B A          lo R G B A
    {ColorFormat::RGBA8, "RGBA8", 4, false, {0, 1, 2, 3}, {-1, -1, -1, -1}, {-1, -1, -1, -1}, false},
    {ColorFormat::RGB8, "RGB8", 3, false, {0, 1, 2, -1}, {-1, -1, -1, -1}, {-1, -1, -1, -1}, false},
    {ColorFormat::RGB565, "RGB565", 2, true, {-1, -1, -1, -1}, {15, 10, 4, -1}, {11, 5, 0, -1}, false},
    {ColorFormat::RGBA4444, "RGBA4444", 2, true, {-1, -1, -1, -1}, {15, 11, 7, 3}, {12, 8, 4, 0}, false},
    {ColorFormat::RGBA5551, "RGBA5551", 2, true, {-1, -1, -1, -1}, {15, 10, 5, 0}, {11, 6, 1, 0}, false},
    {ColorFormat::L8, "L8", 1, false, {0, -1, -1, -1}, {-1, -1, -1, -1}, {-1, -1, -1, -1}, true},
    {ColorFormat::A8, "A8", 1, false, {-1, -1, -1, 0}, {-1, -1, -1, -1}, {-1, -1, -1, -1}, false},
};

inline constexpr ColorFormat ALL_FORMATS[] = {ColorFormat::RGBA8,    ColorFormat::RGB8,     ColorFormat::RGB565,
                                              ColorFormat::RGBA4444, ColorFormat::RGBA5551, ColorFormat::L8,
                                              ColorFormat::A8};

inline const FormatSpec& formatSpec(ColorFormat f) {
    for (const FormatSpec& s : FORMAT_SPECS)
        if (s.format == f) return s;
    return FORMAT_SPECS[0];
}

/// Integer channel values R, G, B, A (L8: R is L); an absent channel is 0.
using Pixel = std::array<unsigned, 4>;
using Mask = std::array<bool, 4>;

inline bool hasChannel(const FormatSpec& s, int ch) {
    const auto c = static_cast<std::size_t>(ch);
    return s.packed16 ? s.hi[c] >= 0 : s.byteOf[c] >= 0;
}
inline int channelBitCount(const FormatSpec& s, int ch) {
    const auto c = static_cast<std::size_t>(ch);
    if (!hasChannel(s, ch)) return 0;
    return s.packed16 ? s.hi[c] - s.lo[c] + 1 : 8;
}
/// 2^b − 1, 0 for an absent channel.
inline unsigned channelMaxOf(const FormatSpec& s, int ch) { return (1u << channelBitCount(s, ch)) - 1u; }
inline int channelLowBit(const FormatSpec& s, int ch) {
    const auto c = static_cast<std::size_t>(ch);
    return s.packed16 ? s.lo[c] : 8 * s.byteOf[c];
}

/// The pixel as one integer: the uint16 of a packed format, else byte i at bits 8i.
inline std::uint32_t toWord(const FormatSpec& s, const Pixel& v) {
    std::uint32_t w = 0;
    for (int ch = 0; ch < 4; ++ch)
        if (hasChannel(s, ch)) w |= (v[static_cast<std::size_t>(ch)] & channelMaxOf(s, ch)) << channelLowBit(s, ch);
    return w;
}
inline Pixel fromWord(const FormatSpec& s, std::uint32_t w) {
    Pixel v{0, 0, 0, 0};
    for (int ch = 0; ch < 4; ++ch)
        if (hasChannel(s, ch)) v[static_cast<std::size_t>(ch)] = (w >> channelLowBit(s, ch)) & channelMaxOf(s, ch);
    return v;
}
/// The word bits the channels enabled by `mask` occupy.
inline std::uint32_t maskBits(const FormatSpec& s, const Mask& mask) {
    std::uint32_t m = 0;
    for (int ch = 0; ch < 4; ++ch)
        if (hasChannel(s, ch) && mask[static_cast<std::size_t>(ch)]) m |= channelMaxOf(s, ch) << channelLowBit(s, ch);
    return m;
}
/// Every bit of the word that belongs to some channel.
inline std::uint32_t allBits(const FormatSpec& s) { return maskBits(s, {true, true, true, true}); }

/// Reads a pixel from memory as the table lays it out.
inline Pixel decode(const FormatSpec& s, const std::uint8_t* p) {
    Pixel v{0, 0, 0, 0};
    if (s.packed16) {
        std::uint16_t w;
        std::memcpy(&w, p, 2);
        for (std::size_t c = 0; c < 4; ++c)
            if (s.hi[c] >= 0) v[c] = (unsigned{w} >> s.lo[c]) & ((1u << (s.hi[c] - s.lo[c] + 1)) - 1u);
    } else {
        for (std::size_t c = 0; c < 4; ++c)
            if (s.byteOf[c] >= 0) v[c] = p[s.byteOf[c]];
    }
    return v;
}
/// Writes a pixel to memory (every byte of the pixel belongs to some channel).
inline void encode(const FormatSpec& s, std::uint8_t* p, const Pixel& v) {
    if (s.packed16) {
        unsigned w = 0;
        for (std::size_t c = 0; c < 4; ++c)
            if (s.hi[c] >= 0) w |= (v[c] & ((1u << (s.hi[c] - s.lo[c] + 1)) - 1u)) << s.lo[c];
        const auto w16 = static_cast<std::uint16_t>(w);
        std::memcpy(p, &w16, 2);
    } else {
        for (std::size_t c = 0; c < 4; ++c)
            if (s.byteOf[c] >= 0) p[s.byteOf[c]] = static_cast<std::uint8_t>(v[c]);
    }
}

/// What blending sees as the destination (Surface.h "reads as"): a missing alpha
/// is 1, missing colour 0, L8 is (L, L, L, 1).
inline std::array<double, 4> readsAs(const FormatSpec& s, const Pixel& v) {
    std::array<double, 4> d{0, 0, 0, 1};
    for (int ch = 0; ch < 4; ++ch)
        if (hasChannel(s, ch))
            d[static_cast<std::size_t>(ch)] = double(v[static_cast<std::size_t>(ch)]) / double(channelMaxOf(s, ch));
    if (s.luminance) d[1] = d[2] = d[0];
    return d;
}

inline double clamp01(double c) { return c < 0.0 ? 0.0 : (c > 1.0 ? 1.0 : c); }

/// §2.13.9: round(clamp(c)·max) (ties up; the tests keep away from ties or allow both).
inline unsigned roundToGrid(double c, unsigned max) {
    return static_cast<unsigned>(std::floor(clamp01(c) * double(max) + 0.5));
}
/// The spec conversion of a colour to a format's channel values (L8 from R).
inline Pixel convert(const FormatSpec& s, const std::array<double, 4>& c) {
    Pixel v{0, 0, 0, 0};
    for (int ch = 0; ch < 4; ++ch)
        if (hasChannel(s, ch))
            v[static_cast<std::size_t>(ch)] = roundToGrid(c[static_cast<std::size_t>(ch)], channelMaxOf(s, ch));
    return v;
}

/// Does `got` equal round(clamp(c)·max)? Where c·max lies within 1e-4 of a
/// rounding boundary (k + 1/2) the float evaluation may land on either side, so
/// both neighbours are accepted there.
inline bool roundMatches(double c, unsigned max, unsigned got) {
    const double v = clamp01(c) * double(max);
    const double frac = v - std::floor(v);
    if (std::abs(frac - 0.5) < 1e-4) return got == unsigned(std::floor(v)) || got == unsigned(std::floor(v)) + 1u;
    return got == roundToGrid(c, max);
}

/// Seeded generator: std::mt19937's output is fixed by the standard, the
/// distributions are not, so values are made from the raw output.
struct Rng {
    std::mt19937 gen;
    explicit Rng(std::uint32_t seed) : gen(seed) {}
    /// Uniform in [0, 1), exactly representable as a float (24 bits).
    float unit() { return static_cast<float>(gen() >> 8) * (1.0f / 16777216.0f); }
    /// Uniform integer in [0, n].
    unsigned upTo(unsigned n) { return static_cast<unsigned>(gen() % (n + 1u)); }
};

/// A random pixel on the format's grid.
inline Pixel randomPixel(const FormatSpec& s, Rng& rng) {
    Pixel v{0, 0, 0, 0};
    for (int ch = 0; ch < 4; ++ch)
        if (hasChannel(s, ch)) v[static_cast<std::size_t>(ch)] = rng.upTo(channelMaxOf(s, ch));
    return v;
}

/// An owned colour plane of `format`: rows of width·bytes plus `padBytes`, and
/// TAIL bytes after the last row, all of it first filled with GUARD.
struct FormatTarget {
    static constexpr std::uint8_t GUARD = 0xA5;
    static constexpr std::size_t TAIL = 16;

    const FormatSpec* spec;
    int width, height;
    std::size_t stride;
    std::vector<std::uint8_t> mem;

    FormatTarget(ColorFormat f, int w, int h, int padBytes = 0)
        : spec(&formatSpec(f)), width(w), height(h),
          stride(static_cast<std::size_t>(w) * static_cast<std::size_t>(formatSpec(f).bytes) +
                 static_cast<std::size_t>(padBytes)),
          mem(stride * static_cast<std::size_t>(h) + TAIL, GUARD) {}

    Surfaces surfaces() {
        Surfaces s;
        s.width = width;
        s.height = height;
        s.color.pixels = mem.data();
        s.color.rowStride = stride;
        s.color.format = spec->format;
        return s;
    }
    Viewport fullViewport() const {
        Viewport v;
        v.width = width;
        v.height = height;
        return v;
    }
    std::size_t offset(int x, int y) const {
        return static_cast<std::size_t>(y) * stride + static_cast<std::size_t>(x) * static_cast<std::size_t>(spec->bytes);
    }
    Pixel at(int x, int y) const { return decode(*spec, mem.data() + offset(x, y)); }
    void set(int x, int y, const Pixel& v) { encode(*spec, mem.data() + offset(x, y), v); }
    void fill(const Pixel& v) {
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x) set(x, y, v);
    }
    /// Bytes outside every pixel (row padding, tail) that no longer hold GUARD.
    std::size_t outsideBytesChanged() const {
        const std::size_t rowBytes = static_cast<std::size_t>(width) * static_cast<std::size_t>(spec->bytes);
        std::size_t n = 0;
        for (std::size_t i = 0; i < mem.size(); ++i) {
            const bool inPixel = i < stride * static_cast<std::size_t>(height) && i % stride < rowBytes;
            if (!inPixel && mem[i] != GUARD) ++n;
        }
        return n;
    }
};

/// The 4×4 ordered-dither (Bayer) matrix of §4.1.8 as Surface.h/ColorPixel.h
/// document it, indexed [y & 3][x & 3] with (0, 0) the top-left pixel.
inline constexpr int BAYER4[4][4] = {{0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9}, {15, 7, 13, 5}};

/// The dither threshold t(x, y) = (B[y & 3][x & 3] + 1/2) / 16.
inline double ditherT(int x, int y) { return (BAYER4[y & 3][x & 3] + 0.5) / 16.0; }

/// Does `got` equal floor(v + t)? Where v + t lies within 1e-4 of an integer
/// (the float evaluation may land on either side) both neighbours are accepted.
inline bool ditherMatches(double v, double t, unsigned got) {
    const double s = v + t;
    const double n = std::round(s);
    if (std::abs(s - n) < 1e-4) return double(got) == n || double(got) == n - 1.0;
    return double(got) == std::floor(s);
}

/// Fills every pixel of `t` with a random value of its format; returns them, row by row.
inline std::vector<Pixel> fillRandom(FormatTarget& t, Rng& rng) {
    std::vector<Pixel> values;
    for (int y = 0; y < t.height; ++y)
        for (int x = 0; x < t.width; ++x) {
            values.push_back(randomPixel(*t.spec, rng));
            t.set(x, y, values.back());
        }
    return values;
}

/// One synchronous rasterizer for every frame of a test file (frames are
/// independent; constructing one per frame is what costs time under ASan).
inline Rasterizer& sharedRasterizer() {
    static Rasterizer r(0);
    return r;
}

/// Runs one frame on `t`: record(rasterizer) between beginFrame and finish.
template <class F>
void frame(FormatTarget& t, F&& record) {
    Rasterizer& r = sharedRasterizer();
    r.beginFrame(t.surfaces(), t.fullViewport());
    record(r);
    r.finish();
}

} // namespace tessera::rast::test
