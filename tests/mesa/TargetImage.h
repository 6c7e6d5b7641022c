// An owned render target in the rasterizer's own memory layouts (Surface.h): the
// colour plane, the depth plane in its DepthFormat and, for D32FS8, the separate
// stencil plane. Both sides of the Mesa comparison use it: the rasterizer draws
// into surfaces() directly, MesaReference uploads it, renders and reads the
// result back into the same layouts. Rows are tightly packed, row 0 the top row.
#pragma once

#include <rasterizer/Surface.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <optional>
#include <vector>

namespace tessera::test::mesa {

using rast::ColorFormat;
// bytesPerPixel(ColorFormat) is rast::bytesPerPixel (Surface.h), found by ADL.

/// Bits of R, G, B, A stored by a colour format (0: channel absent). L8's
/// luminance counts as R: it is written from the fragment's R (Surface.h).
inline std::array<int, 4> channelBits(ColorFormat format) noexcept {
    switch (format) {
    case ColorFormat::RGBA8: return {8, 8, 8, 8};
    case ColorFormat::RGB8: return {8, 8, 8, 0};
    case ColorFormat::RGB565: return {5, 6, 5, 0};
    case ColorFormat::RGBA4444: return {4, 4, 4, 4};
    case ColorFormat::RGBA5551: return {5, 5, 5, 1};
    case ColorFormat::L8: return {8, 0, 0, 0};
    case ColorFormat::A8: return {0, 0, 0, 8};
    }
    return {8, 8, 8, 8};
}

inline const char* name(ColorFormat format) noexcept {
    switch (format) {
    case ColorFormat::RGBA8: return "RGBA8";
    case ColorFormat::RGB8: return "RGB8";
    case ColorFormat::RGB565: return "RGB565";
    case ColorFormat::RGBA4444: return "RGBA4444";
    case ColorFormat::RGBA5551: return "RGBA5551";
    case ColorFormat::L8: return "L8";
    case ColorFormat::A8: return "A8";
    }
    return "?";
}

inline const char* name(rast::DepthFormat format) noexcept {
    switch (format) {
    case rast::DepthFormat::D16: return "D16";
    case rast::DepthFormat::D24S8: return "D24S8";
    case rast::DepthFormat::D32F: return "D32F";
    case rast::DepthFormat::D32FS8: return "D32FS8";
    }
    return "?";
}

inline bool hasStencilBits(rast::DepthFormat format) noexcept {
    return format == rast::DepthFormat::D24S8 || format == rast::DepthFormat::D32FS8;
}

struct TargetImage {
    int width = 0, height = 0;
    ColorFormat colorFormat = ColorFormat::RGBA8;
    std::optional<rast::DepthFormat> depthFormat; ///< empty: no depth (and no stencil) plane

    std::vector<std::uint8_t> color;      ///< width·height·bytesPerPixel(colorFormat)
    std::vector<std::uint16_t> depth16;   ///< D16
    std::vector<std::uint32_t> depth24s8; ///< D24S8: depth << 8 | stencil
    std::vector<float> depth32f;          ///< D32F, D32FS8
    std::vector<std::uint8_t> stencil8;   ///< D32FS8

    TargetImage() = default;
    TargetImage(int w, int h, ColorFormat cf, std::optional<rast::DepthFormat> df)
        : width(w), height(h), colorFormat(cf), depthFormat(df) {
        const auto n = pixelCount();
        color.assign(n * static_cast<std::size_t>(bytesPerPixel(cf)), 0);
        if (!df) return;
        switch (*df) {
        case rast::DepthFormat::D16: depth16.assign(n, 0xFFFF); break;
        case rast::DepthFormat::D24S8: depth24s8.assign(n, 0xFFFFFF00u); break;
        case rast::DepthFormat::D32F: depth32f.assign(n, 1.0f); break;
        case rast::DepthFormat::D32FS8:
            depth32f.assign(n, 1.0f);
            stencil8.assign(n, 0);
            break;
        }
    }

    std::size_t pixelCount() const noexcept {
        return static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    }
    std::size_t index(int x, int y) const noexcept {
        return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x);
    }
    bool hasStencil() const noexcept { return depthFormat && hasStencilBits(*depthFormat); }

    /// The rasterizer's view of this target (valid while the image is alive and not resized).
    rast::Surfaces surfaces() {
        rast::Surfaces s;
        s.width = width;
        s.height = height;
        s.color.pixels = color.data();
        s.color.rowStride = static_cast<std::size_t>(width) * static_cast<std::size_t>(bytesPerPixel(colorFormat));
        s.color.format = colorFormat;
        if (depthFormat) {
            s.depth.format = *depthFormat;
            s.depth.rowStride = static_cast<std::size_t>(width);
            switch (*depthFormat) {
            case rast::DepthFormat::D16: s.depth.values = depth16.data(); break;
            case rast::DepthFormat::D24S8: s.depth.values = depth24s8.data(); break;
            case rast::DepthFormat::D32F:
            case rast::DepthFormat::D32FS8: s.depth.values = depth32f.data(); break;
            }
            if (*depthFormat == rast::DepthFormat::D32FS8)
                s.stencil = {stencil8.data(), static_cast<std::size_t>(width)};
        }
        return s;
    }

    /// The stored depth as an integer: the unorm value for D16/D24S8, the bit
    /// pattern for the float formats (so equality is exact).
    std::uint32_t depthBits(int x, int y) const noexcept {
        const std::size_t i = index(x, y);
        switch (*depthFormat) {
        case rast::DepthFormat::D16: return depth16[i];
        case rast::DepthFormat::D24S8: return depth24s8[i] >> 8;
        default: {
            std::uint32_t bits = 0;
            std::memcpy(&bits, &depth32f[i], sizeof bits);
            return bits;
        }
        }
    }
    /// The stored depth as a value in [0, 1].
    double depthValue(int x, int y) const noexcept {
        switch (*depthFormat) {
        case rast::DepthFormat::D16: return depth16[index(x, y)] / 65535.0;
        case rast::DepthFormat::D24S8: return (depth24s8[index(x, y)] >> 8) / 16777215.0;
        default: return depth32f[index(x, y)];
        }
    }
    std::uint8_t stencilAt(int x, int y) const noexcept {
        if (!hasStencil()) return 0;
        return *depthFormat == rast::DepthFormat::D24S8 ? static_cast<std::uint8_t>(depth24s8[index(x, y)] & 0xFFu)
                                                         : stencil8[index(x, y)];
    }

    /// The stored channels of a pixel as integers in the format's own bits
    /// (R, G, B, A; absent channels 0; L8's luminance as R).
    std::array<unsigned, 4> channels(int x, int y) const noexcept {
        const std::uint8_t* p = &color[index(x, y) * static_cast<std::size_t>(bytesPerPixel(colorFormat))];
        std::uint16_t word = 0; // the 16-bit formats: one native word (GL_UNSIGNED_SHORT_5_6_5 etc.)
        if (bytesPerPixel(colorFormat) == 2) std::memcpy(&word, p, 2);
        const unsigned w = word;
        switch (colorFormat) {
        case ColorFormat::RGBA8: return {p[0], p[1], p[2], p[3]};
        case ColorFormat::RGB8: return {p[0], p[1], p[2], 0};
        case ColorFormat::RGB565: return {w >> 11 & 0x1Fu, w >> 5 & 0x3Fu, w & 0x1Fu, 0};
        case ColorFormat::RGBA4444: return {w >> 12 & 0xFu, w >> 8 & 0xFu, w >> 4 & 0xFu, w & 0xFu};
        case ColorFormat::RGBA5551: return {w >> 11 & 0x1Fu, w >> 6 & 0x1Fu, w >> 1 & 0x1Fu, w & 0x1u};
        case ColorFormat::L8: return {p[0], 0, 0, 0};
        case ColorFormat::A8: return {0, 0, 0, p[0]};
        }
        return {};
    }
    /// The pixel as RGBA8 for viewing: channels expanded to 8 bits, absent alpha
    /// opaque, L8 as grey; A8 as grey too (its alpha as the grey level), since an
    /// image of (0, 0, 0, A) shows nothing.
    std::array<std::uint8_t, 4> rgba8(int x, int y) const noexcept {
        const auto c = channels(x, y);
        const auto bits = channelBits(colorFormat);
        std::array<std::uint8_t, 4> out{0, 0, 0, 255};
        for (std::size_t k = 0; k < 4; ++k)
            if (bits[k] > 0) {
                const unsigned maxv = (1u << bits[k]) - 1u;
                out[k] = static_cast<std::uint8_t>((c[k] * 255u + maxv / 2) / maxv);
            }
        if (colorFormat == ColorFormat::L8) out[1] = out[2] = out[0];
        if (colorFormat == ColorFormat::A8) out = {out[3], out[3], out[3], 255};
        return out;
    }
};

} // namespace tessera::test::mesa
