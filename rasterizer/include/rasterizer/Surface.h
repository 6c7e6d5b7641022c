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

/// Depth plane: 32-bit float window-space depth in [0, 1].
struct DepthSurface {
    float* values = nullptr;        ///< null: no depth plane (depth test and write are off)
    std::size_t rowStride = 0;      ///< floats between rows
};

struct Surfaces {
    int width = 0;
    int height = 0;
    ColorSurface color;
    DepthSurface depth;
};

/// Viewport transform (glViewport, glDepthRangef), in target pixels, origin at the
/// top-left of the target.
struct Viewport {
    int x = 0, y = 0, width = 0, height = 0;
    float depthNear = 0.0f, depthFar = 1.0f;
};

} // namespace tessera::rast
