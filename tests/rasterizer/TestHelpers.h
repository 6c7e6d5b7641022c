// Shared helpers of the rasterizer tests: an owned RGBA8 + float depth target,
// and builders for draw commands whose positions are given directly in clip
// space (identity matrices). Public rasterizer API only.
#pragma once

#include "support/DrawBuilders.h"

#include <rasterizer/Rasterizer.h>

#include <cstdint>
#include <vector>

namespace tessera::rast::test {

struct Target {
    int width, height;
    std::vector<std::uint8_t> color;
    std::vector<float> depth;

    Target(int w, int h, bool withDepth = true)
        : width(w), height(h), color(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4, 0),
          depth(withDepth ? static_cast<std::size_t>(w) * static_cast<std::size_t>(h) : 0, 1.0f) {}

    Surfaces surfaces() {
        Surfaces s;
        s.width = width;
        s.height = height;
        s.color.pixels = color.data();
        s.color.rowStride = static_cast<std::size_t>(width) * 4;
        if (!depth.empty()) {
            s.depth.values = depth.data();
            s.depth.rowStride = static_cast<std::size_t>(width);
        }
        return s;
    }
    Viewport fullViewport() const {
        Viewport v;
        v.width = width;
        v.height = height;
        return v;
    }
    std::uint8_t at(int x, int y, int c = 0) const {
        return color[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 4 +
                     static_cast<std::size_t>(c)];
    }
    float depthAt(int x, int y) const {
        return depth[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)];
    }
};

using tessera::test::makeDraw; // support/DrawBuilders.h

/// Window position (pixels, y down, origin top-left) → clip-space x, y for a
/// full-target viewport with w = 1.
inline void windowToClip(double wx, double wy, int width, int height, float& x, float& y) {
    x = static_cast<float>(wx / width * 2.0 - 1.0);
    y = static_cast<float>(1.0 - wy / height * 2.0);
}

/// Two triangles covering window rectangle [x0, x1] × [y0, y1] at NDC depth z.
inline std::vector<float> rectPositions(double x0, double y0, double x1, double y1, int width, int height,
                                        float z = 0.0f) {
    float ax, ay, bx, by;
    windowToClip(x0, y0, width, height, ax, ay);
    windowToClip(x1, y1, width, height, bx, by);
    return {ax, ay, z, 1, bx, ay, z, 1, bx, by, z, 1, ax, ay, z, 1, bx, by, z, 1, ax, by, z, 1};
}

inline void setColor(DrawCommand& cmd, float r, float g, float b, float a) { cmd.uniforms.color = {r, g, b, a}; }

} // namespace tessera::rast::test
