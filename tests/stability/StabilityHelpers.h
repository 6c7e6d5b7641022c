// Shared helpers of the stability tests: an owned RGBA8 + float depth target,
// draw builders for clip-space and window-space (1/256 px) triangles, one-call
// rendering with the frame's statistics, and comparisons against the reference
// rasterizer (support/ReferenceRasterizer.h). Public APIs only.
#pragma once

#include "support/DrawBuilders.h"
#include "support/ReferenceRasterizer.h"

#include <rasterizer/Rasterizer.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

namespace tessera::stability {

using namespace tessera::rast;
using tessera::test::CoverageMap;
using tessera::test::FixedPoint;
using Clip4 = std::array<float, 4>;

inline constexpr int W = 256, H = 256;

struct Target {
    int width, height;
    std::vector<std::uint8_t> color;
    std::vector<float> depth;

    Target(int w = W, int h = H)
        : width(w), height(h), color(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4, 0),
          depth(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 1.0f) {}
    Surfaces surfaces() {
        Surfaces s;
        s.width = width;
        s.height = height;
        s.color.pixels = color.data();
        s.color.rowStride = static_cast<std::size_t>(width) * 4;
        s.depth.values = depth.data();
        s.depth.rowStride = static_cast<std::size_t>(width);
        return s;
    }
    std::size_t index(int x, int y) const {
        return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x);
    }
    std::uint8_t at(int x, int y, int c = 0) const { return color[index(x, y) * 4 + static_cast<std::size_t>(c)]; }
    float depthAt(int x, int y) const { return depth[index(x, y)]; }
};

inline Viewport fullViewport(int w = W, int h = H) {
    Viewport v;
    v.width = w;
    v.height = h;
    return v;
}

using tessera::test::makeDraw; // support/DrawBuilders.h

/// Additive blending (ONE, ONE) at 1/255 per triangle: the red byte counts coverage.
inline void makeAdditive(DrawCommand& cmd) {
    cmd.state.blend.enabled = true;
    cmd.state.blend.srcColor = cmd.state.blend.srcAlpha = BlendFactor::One;
    cmd.state.blend.dstColor = cmd.state.blend.dstAlpha = BlendFactor::One;
    cmd.uniforms.color = {1.0f / 255, 1.0f / 255, 1.0f / 255, 1.0f / 255};
}

/// Depth test ALWAYS with depth write: the depth plane records every fragment.
inline void recordDepth(DrawCommand& cmd) {
    cmd.state.depthTest = true;
    cmd.state.depthFunc = CompareFunc::Always;
    cmd.state.depthWrite = true;
}

struct Frame {
    Target target;
    FrameStats stats;
    explicit Frame(int w = W, int h = H) : target(w, h) {}
    CoverageMap coverage() const {
        CoverageMap m(target.width, target.height);
        for (int y = 0; y < target.height; ++y)
            for (int x = 0; x < target.width; ++x) m.add(x, y, target.at(x, y, 0));
        return m;
    }
    bool allFiniteDepth() const {
        for (float z : target.depth)
            if (!std::isfinite(z) || z < 0.0f || z > 1.0f) return false;
        return true;
    }
};

/// Clears to colour 0 and depth 1, draws every command, finishes.
inline Frame render(const std::vector<DrawCommand>& cmds, int threads = 0, int w = W, int h = H,
                    const Viewport* viewport = nullptr) {
    Frame f(w, h);
    Rasterizer rast(threads);
    rast.beginFrame(f.target.surfaces(), viewport ? *viewport : fullViewport(w, h));
    rast.clear({});
    for (const DrawCommand& c : cmds) rast.draw(c);
    rast.finish();
    f.stats = rast.stats();
    return f;
}

/// Window position in 1/256 pixel → exact clip (x, y, 0, 1) for a W×H viewport
/// at the origin (p/256 px → NDC p/(128·W) − 1: dyadic, exact in float).
inline void pushFixed(std::vector<float>& pos, FixedPoint p, int w = W, int h = H, float z = 0.0f) {
    pos.push_back(static_cast<float>(static_cast<double>(p.x) / (128.0 * w) - 1.0));
    pos.push_back(static_cast<float>(1.0 - static_cast<double>(p.y) / (128.0 * h)));
    pos.push_back(z);
    pos.push_back(1.0f);
}

inline FixedPoint fixedPx(double x, double y) { return tessera::test::snapWindow(x, y); }

/// Exact reference coverage of window-space triangles (3 points each).
inline CoverageMap referenceCoverage(const std::vector<FixedPoint>& tris, int w = W, int h = H) {
    CoverageMap m(w, h);
    for (std::size_t i = 0; i + 2 < tris.size(); i += 3)
        tessera::test::rasterizeExact(tris[i], tris[i + 1], tris[i + 2], {0, 0, w - 1, h - 1}, m);
    return m;
}

/// "" when equal, else the mismatch count and the first mismatch.
inline std::string diffCoverage(const CoverageMap& actual, const CoverageMap& expected) {
    long n = 0;
    std::ostringstream s;
    for (int y = 0; y < actual.height(); ++y)
        for (int x = 0; x < actual.width(); ++x)
            if (actual.at(x, y) != expected.at(x, y)) {
                if (n == 0)
                    s << "first mismatch at (" << x << ", " << y << "): got " << actual.at(x, y) << ", expected "
                      << expected.at(x, y);
                ++n;
            }
    if (n == 0) return {};
    s << "; " << n << " mismatching pixels";
    return s.str();
}

/// Float clip position of an eye-space point, with the vertex stage's arithmetic
/// (column-major, out[r] = m[r]·x + m[4+r]·y + m[8+r]·z + m[12+r]·w, in float).
inline Clip4 transform(const Mat4& m, const Clip4& v) {
    Clip4 out{};
    for (std::size_t r = 0; r < 4; ++r)
        out[r] = m[r] * v[0] + m[4 + r] * v[1] + m[8 + r] * v[2] + m[12 + r] * v[3];
    return out;
}

/// glFrustum-style perspective (column-major).
inline Mat4 perspective(double fovyDeg, double aspect, double n, double f) {
    const double t = 1.0 / std::tan(fovyDeg * 3.14159265358979323846 / 360.0);
    Mat4 p{};
    p[0] = static_cast<float>(t / aspect);
    p[5] = static_cast<float>(t);
    p[10] = static_cast<float>((f + n) / (n - f));
    p[11] = -1.0f;
    p[14] = static_cast<float>(2.0 * f * n / (n - f));
    return p;
}

/// Pixel centres closer than this to a clipped edge may go either way: the
/// clipper's float intersections move an edge by ≤ ~1e-2 px on screen (ulp of a
/// guard-band coordinate ≈ 30720·2^-24 px, plus 1/512 px snapping), with room.
constexpr double CLIP_MARGIN = 1.0 / 16;

struct RegionCheck {
    long leaks = 0;     ///< covered although outside every triangle's visible part
    long holes = 0;     ///< inside exactly one triangle's visible part, not covered once
    long overdraw = 0;  ///< covered more often than the number of triangles that may own it
    long boundary = 0;  ///< within the margin of an edge (not checked)
    long covered = 0;
};

inline RegionCheck checkRegions(const CoverageMap& actual, const std::vector<tessera::test::VisibleRegion>& regions, double margin) {
    RegionCheck r;
    for (int y = 0; y < actual.height(); ++y)
        for (int x = 0; x < actual.width(); ++x) {
            int inside = 0, possible = 0;
            for (const tessera::test::VisibleRegion& reg : regions) {
                const tessera::test::PixelClass c = tessera::test::classify(reg, x, y, margin);
                if (c != tessera::test::PixelClass::Outside) ++possible;
                if (c == tessera::test::PixelClass::Inside) ++inside;
                if (c == tessera::test::PixelClass::Boundary) ++r.boundary;
            }
            const int n = actual.at(x, y);
            if (n > 0) ++r.covered;
            if (n > 0 && possible == 0) ++r.leaks;
            if (inside == 1 && possible == 1 && n != 1) ++r.holes;
            if (n > possible) ++r.overdraw;
        }
    return r;
}


} // namespace tessera::stability
