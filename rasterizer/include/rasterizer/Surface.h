// Render-target surfaces the rasterizer draws into. The caller owns the memory;
// the rasterizer only writes inside [0, width) × [0, height) between
// Rasterizer::beginFrame() and Rasterizer::finish().
//
// Coordinates: pixel (0, 0) is the top-left pixel of the image (row 0 is the
// first row in memory), as image files store it. The viewport maps NDC y = +1
// to the top row.
#pragma once

#include <cstddef>
#include <cstdint>

namespace tessera::rast {

/// Storage of the colour plane. The fragment colour is clamped to [0, 1] and
/// converted to each channel's b bits as round(c·(2^b − 1)) (§2.13.9), or with
/// dithering to one of the two nearest representable values (§4.1.8).
///
/// | format   | bytes | layout                                              | reads as         |
/// |----------|-------|-----------------------------------------------------|------------------|
/// | RGBA8    | 4     | bytes R, G, B, A                                    | (R, G, B, A)     |
/// | RGB8     | 3     | bytes R, G, B                                       | (R, G, B, 1)     |
/// | RGB565   | 2     | native uint16, R 15–11, G 10–5, B 4–0 (GL_UNSIGNED_SHORT_5_6_5)   | (R, G, B, 1) |
/// | RGBA4444 | 2     | native uint16, R 15–12, G 11–8, B 7–4, A 3–0 (…_4_4_4_4)          | (R, G, B, A) |
/// | RGBA5551 | 2     | native uint16, R 15–11, G 10–6, B 5–1, A 0 (…_5_5_5_1)            | (R, G, B, A) |
/// | L8       | 1     | luminance, written from the fragment's R            | (L, L, L, 1)     |
/// | A8       | 1     | alpha                                               | (0, 0, 0, A)     |
///
/// "Reads as" is what blending sees as the destination (a missing alpha is 1,
/// missing colour 0, as GL treats a buffer without those bits). The colour write
/// mask's R governs L8's luminance, its A governs A8.
enum class ColorFormat : std::uint8_t { RGBA8, RGB8, RGB565, RGBA4444, RGBA5551, L8, A8 };

/// Bytes per pixel of `format` (the table above).
constexpr int bytesPerPixel(ColorFormat format) noexcept {
    switch (format) {
    case ColorFormat::RGBA8: return 4;
    case ColorFormat::RGB8: return 3;
    case ColorFormat::RGB565:
    case ColorFormat::RGBA4444:
    case ColorFormat::RGBA5551: return 2;
    case ColorFormat::L8:
    case ColorFormat::A8: return 1;
    }
    return 4;
}

/// Colour plane in `format`; rows of width · bytesPerPixel(format) bytes or more.
struct ColorSurface {
    std::uint8_t* pixels = nullptr; ///< null: no colour plane
    std::size_t rowStride = 0;      ///< bytes between rows
    ColorFormat format = ColorFormat::RGBA8;
};

/// Storage of the depth (and stencil) plane (§2.11.1, §4.1.5). Fragment depth and
/// cleared depth are quantized to the format before they are compared or stored:
///
/// | format | element        | depth                       | stencil                  |
/// |--------|----------------|-----------------------------|--------------------------|
/// | D16    | uint16         | round(z·(2^16 − 1))         | none                     |
/// | D24S8  | uint32         | round(z·(2^24 − 1)) << 8    | low 8 bits of the word   |
/// | D32F   | float          | (float) z                   | none                     |
/// | D32FS8 | float          | (float) z                   | Surfaces::stencil (uint8)|
enum class DepthFormat : std::uint8_t { D16, D24S8, D32F, D32FS8 };

/// Depth plane: window-space depth in [0, 1], stored as `format` says.
struct DepthSurface {
    void* values = nullptr;         ///< null: no depth plane (depth test and write are off)
    std::size_t rowStride = 0;      ///< elements (pixels) between rows
    DepthFormat format = DepthFormat::D32F;
};

/// Separate 8-bit stencil plane, used with DepthFormat::D32FS8 only (D24S8 keeps
/// its stencil inside the depth words).
struct StencilSurface {
    std::uint8_t* values = nullptr; ///< null: no separate stencil plane
    std::size_t rowStride = 0;      ///< bytes between rows
};

/// Multisampling (GLES 1.1 §3.2): with `samples` = 4 every plane holds four
/// samples per pixel, stored next to each other — sample s of pixel (x, y) is
/// element (or colour pixel) 4·x + s of row y, so rows hold 4·width elements
/// and rowStride counts them as before. Sample positions, in pixels from the
/// pixel's top-left corner (the 4× rotated grid; exact in 1/256 pixel):
///     s0 (0.375, 0.125)  s1 (0.875, 0.375)  s2 (0.125, 0.625)  s3 (0.625, 0.875)
/// A pixel's colour is the average of its samples: resolveSamples() (Resolve.h).
inline constexpr int MAX_SAMPLES = 4;

struct Surfaces {
    int width = 0;
    int height = 0;
    int samples = 1;              ///< 1 or MAX_SAMPLES (4)
    ColorSurface color;
    DepthSurface depth;
    StencilSurface stencil;
};

/// Viewport transform (glViewport, glDepthRangef), in target pixels, origin at the
/// top-left of the target.
struct Viewport {
    int x = 0, y = 0, width = 0, height = 0;
    float depthNear = 0.0f, depthFar = 1.0f;
};

} // namespace tessera::rast
