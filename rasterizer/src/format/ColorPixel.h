// ColorPixel: reading, converting and writing one pixel of a colour plane in any
// ColorFormat (the table in <rasterizer/Surface.h>). Everything the fragment
// programs and clears do to colour memory goes through here, so the formats are
// described once:
//
//   - a pixel is loaded as one raw word; channel ch occupies `bits[ch]` bits at
//     `shift[ch]` (0 bits: the format has no such channel);
//   - conversion to the format is q = floor(c·(2^b − 1) + t) for c clamped to
//     [0, 1]: t = 1/2 rounds to nearest (§2.13.9), t from the 4×4 Bayer matrix
//     dithers (§4.1.8) — floor or ceiling of c·(2^b − 1), never anything else;
//   - a store replaces only the bits of the channels the write mask enables.
//
// The 8-bit formats are byte arrays (byte 0 = R); the 16-bit ones are native
// uint16 words, as GL's packed UNSIGNED_SHORT types.
#pragma once

#include "fragment/stages/ColorConvert.h"

#include <rasterizer/Surface.h>

#include <cstdint>
#include <cstring>

namespace tessera::rast {

struct ColorLayout {
    int bytes;
    int bits[4];   ///< R, G, B, A; 0 = absent
    int shift[4];
    bool luminance; ///< L8: G and B read as R
};

constexpr ColorLayout colorLayout(ColorFormat f) noexcept {
    switch (f) {
    case ColorFormat::RGBA8: return {4, {8, 8, 8, 8}, {0, 8, 16, 24}, false};
    case ColorFormat::RGB8: return {3, {8, 8, 8, 0}, {0, 8, 16, 0}, false};
    case ColorFormat::RGB565: return {2, {5, 6, 5, 0}, {11, 5, 0, 0}, false};
    case ColorFormat::RGBA4444: return {2, {4, 4, 4, 4}, {12, 8, 4, 0}, false};
    case ColorFormat::RGBA5551: return {2, {5, 5, 5, 1}, {11, 6, 1, 0}, false};
    case ColorFormat::L8: return {1, {8, 0, 0, 0}, {0, 0, 0, 0}, true};
    case ColorFormat::A8: return {1, {0, 0, 0, 8}, {0, 0, 0, 0}, false};
    }
    return {4, {8, 8, 8, 8}, {0, 8, 16, 24}, false};
}

constexpr std::uint32_t channelMax(const ColorLayout& l, int ch) noexcept {
    return (1u << l.bits[ch]) - 1u;
}

/// The raw bits the channels enabled by `mask` occupy.
constexpr std::uint32_t writeBits(const ColorLayout& l, const bool mask[4]) noexcept {
    std::uint32_t m = 0;
    for (int ch = 0; ch < 4; ++ch)
        if (mask[ch]) m |= channelMax(l, ch) << l.shift[ch];
    return m;
}

inline std::uint32_t loadRaw(const ColorLayout& l, const std::uint8_t* p) noexcept {
    switch (l.bytes) {
    case 4: return std::uint32_t{p[0]} | std::uint32_t{p[1]} << 8 | std::uint32_t{p[2]} << 16 | std::uint32_t{p[3]} << 24;
    case 3: return std::uint32_t{p[0]} | std::uint32_t{p[1]} << 8 | std::uint32_t{p[2]} << 16;
    case 2: {
        std::uint16_t w;
        std::memcpy(&w, p, 2);
        return w;
    }
    default: return p[0];
    }
}

inline void storeRaw(const ColorLayout& l, std::uint8_t* p, std::uint32_t raw) noexcept {
    switch (l.bytes) {
    case 4: p[3] = static_cast<std::uint8_t>(raw >> 24); [[fallthrough]];
    case 3:
        p[2] = static_cast<std::uint8_t>(raw >> 16);
        p[1] = static_cast<std::uint8_t>(raw >> 8);
        p[0] = static_cast<std::uint8_t>(raw);
        break;
    case 2: {
        const auto w = static_cast<std::uint16_t>(raw);
        std::memcpy(p, &w, 2);
        break;
    }
    default: p[0] = static_cast<std::uint8_t>(raw); break;
    }
}

/// Channel ch of a raw pixel as an integer (0 for an absent channel).
constexpr std::uint32_t channelBits(const ColorLayout& l, std::uint32_t raw, int ch) noexcept {
    return l.bits[ch] ? (raw >> l.shift[ch]) & channelMax(l, ch) : 0u;
}

/// The destination colour blending sees (the "reads as" column).
inline void unpackColor(const ColorLayout& l, std::uint32_t raw, float d[4]) noexcept {
    for (int ch = 0; ch < 4; ++ch) {
        if (l.bits[ch]) d[ch] = static_cast<float>(channelBits(l, raw, ch)) * (1.0f / static_cast<float>(channelMax(l, ch)));
        else d[ch] = ch == 3 ? 1.0f : 0.0f;
    }
    if (l.luminance) d[1] = d[2] = d[0];
}

/// Threshold t of the conversion q = floor(c·max + t) at pixel (x, y): 1/2
/// without dithering, else (B[y mod 4][x mod 4] + 1/2)/16 with B the 4×4 Bayer
/// matrix, so a flat colour averages to itself over each 4×4 block.
inline float ditherThreshold(bool dither, int x, int y) noexcept {
    static constexpr std::uint8_t BAYER[4][4] = {{0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9}, {15, 7, 13, 5}};
    if (!dither) return 0.5f;
    return (static_cast<float>(BAYER[y & 3][x & 3]) + 0.5f) * (1.0f / 16.0f);
}

/// c (any float; NaN counts as 0) converted to the channel's bits.
inline std::uint32_t quantizeChannel(const ColorLayout& l, int ch, float c, float threshold) noexcept {
    return static_cast<std::uint32_t>(saturate(c) * static_cast<float>(channelMax(l, ch)) + threshold);
}

/// The fragment colour converted to the format, as a raw pixel.
inline std::uint32_t packColor(const ColorLayout& l, const float c[4], float threshold) noexcept {
    std::uint32_t raw = 0;
    for (int ch = 0; ch < 4; ++ch)
        if (l.bits[ch]) raw |= quantizeChannel(l, ch, c[ch], threshold) << l.shift[ch];
    return raw;
}

/// The store of the colour write mask (§4.2.2): bits outside `bits` keep `old`.
constexpr std::uint32_t maskedStore(std::uint32_t old, std::uint32_t value, std::uint32_t bits) noexcept {
    return (old & ~bits) | (value & bits);
}

} // namespace tessera::rast
