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

/// Colour plane: RGBA, 8 bits per channel, bytes in R, G, B, A order.
struct ColorSurface {
    std::uint8_t* pixels = nullptr; ///< null: no colour plane
    std::size_t rowStride = 0;      ///< bytes between rows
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

struct Surfaces {
    int width = 0;
    int height = 0;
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
