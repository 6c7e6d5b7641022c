// ReferenceRasterizer: a deliberately simple, obviously-correct model of what the
// rasterizer must produce, written from the definitions rather than from the
// library's code (as the Khronos conformance suite keeps its own reference).
// Used by tests/rasterizer/FillRuleTest.cpp and tests/stability/.
//
// Two references:
//   * exact (int64): window-space vertices snapped to 1/256 pixel exactly as
//     TriangleSetup snaps them, every pixel centre tested against the three edges
//     with the top-left rule stated geometrically (no bias tricks, no stepping).
//     It needs no guard band: up to MAX_EXACT_COORD_PX = 2^21 pixels every
//     coordinate difference is ≤ 2^30 fixed units and every edge value ≤ 2^61.
//   * homogeneous (double): a clip-space triangle's visible part — the points of
//     the triangle with w ≥ ε, −w ≤ z ≤ w — as an intersection of half-planes in
//     window space (homogeneous rasterization, Olano & Greer 1997), with no
//     clipping, no snapping and no division by w. Pixel centres are classified
//     with a margin (in pixels) so float clipping and 1/256 snapping in the
//     library can be bounded rather than matched.
//
// Knows nothing of tiles, threads or fragment state. Public rasterizer headers only.
#pragma once

#include <rasterizer/Surface.h>

#include <array>
#include <cstdint>
#include <vector>

namespace tessera::test {

inline constexpr std::int64_t REF_FIXED_ONE = 256; ///< SUBPIXEL_BITS = 8
/// The exact reference accepts |window coordinate| ≤ 2^21 pixels: then
/// |Δ| ≤ 2^30 fixed units and every edge value stays below 2^61.
inline constexpr double MAX_EXACT_COORD_PX = 2097152.0;
/// The smallest w the rasterizer keeps (the clip plane w ≥ ε; Clipper.h).
inline constexpr double REF_CLIP_W_EPSILON = 1.0 / (1 << 20);

/// A window position in 1/256 pixel, y down, origin top-left.
struct FixedPoint {
    std::int64_t x = 0, y = 0;
    bool operator==(const FixedPoint&) const = default;
};

/// A window-space vertex as setup sees it: snapped position, depth in [0, 1], 1/w.
struct WindowVertex {
    FixedPoint p;
    double z = 0;    ///< window depth, clamped to [0, 1]
    double invW = 1; ///< 1 / max(w, ε)
};

/// Inclusive pixel rectangle; empty when x0 > x1 or y0 > y1.
struct PixelBox {
    int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
    bool contains(int x, int y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
};

/// Per-pixel counts (how many triangles own each pixel centre).
class CoverageMap {
public:
    CoverageMap(int width, int height)
        : width_(width), height_(height), counts_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0) {}
    int width() const { return width_; }
    int height() const { return height_; }
    int at(int x, int y) const { return counts_[index(x, y)]; }
    void add(int x, int y, int n = 1) { counts_[index(x, y)] += n; }
    /// Number of pixels with a non-zero count.
    long covered() const;
    /// Largest count.
    int maxCount() const;
    bool operator==(const CoverageMap&) const = default;

private:
    std::size_t index(int x, int y) const {
        return static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x);
    }
    int width_, height_;
    std::vector<int> counts_;
};

// --- Snapping and the viewport transform -------------------------------------

/// Round to nearest 1/256 pixel, ties up: floor(v·256 + ½) (TriangleSetup's snap).
std::int64_t snapToFixed(double windowCoord);
FixedPoint snapWindow(double x, double y);

/// Clip → window (GLES 1.1 §2.11.1) with the rasterizer's conventions: window
/// x = cx + (w/2)·x_ndc, y = cy − (h/2)·y_ndc (NDC y = +1 is the top row), depth
/// n + (f − n)/2·(z_ndc + 1) clamped to [0, 1]; 1/w from max(w, ε). The same
/// double arithmetic as setup, so snapped positions are bit-identical for
/// triangles that are not clipped.
WindowVertex clipToWindow(const std::array<float, 4>& clip, const rast::Viewport& viewport);

/// Window pixel position → clip (x, y) for w = 1 in `viewport` (NDC, exact when
/// the position is a multiple of 1/256 and the viewport a power of two wide).
std::array<float, 4> windowToClip(double x, double y, const rast::Viewport& viewport, float z = 0.0f);

// --- Exact coverage ------------------------------------------------------------

/// Twice the signed area of (a, b, c) in fixed² units, y down.
std::int64_t doubledArea(FixedPoint a, FixedPoint b, FixedPoint c);

/// True when triangle (a, b, c) — either winding — owns the centre of pixel (px, py):
/// strictly inside every edge, or exactly on an edge that is a top edge
/// (horizontal, the triangle below it) or a left edge (the triangle to its right).
bool ownsPixel(FixedPoint a, FixedPoint b, FixedPoint c, int px, int py);

/// Adds 1 to every pixel of `clip` whose centre the triangle owns. Zero area adds nothing.
void rasterizeExact(FixedPoint a, FixedPoint b, FixedPoint c, const PixelBox& clip, CoverageMap& out);

/// Screen-space barycentrics (λa, λb, λc) of the centre of (px, py): exact integer
/// edge values divided once in double.
std::array<double, 3> barycentricAt(FixedPoint a, FixedPoint b, FixedPoint c, int px, int py);

/// Window depth at the pixel centre: linear in screen space (§3.5.1).
double depthAt(const WindowVertex& a, const WindowVertex& b, const WindowVertex& c, int px, int py);

/// A perspective-correct attribute at the pixel centre (§3.5.1, eq. 3.7):
/// Σ λi/wi·fi / Σ λi/wi, in double.
double perspectiveAt(const WindowVertex& a, const WindowVertex& b, const WindowVertex& c,
                     const std::array<double, 3>& values, int px, int py);

// --- The visible part of a clip-space triangle (no clipper, no snapping) --------

/// a·x + b·y + c ≥ 0 in window pixels (pixel centres at +½), with (a, b) of unit
/// length, so the value is a signed distance in pixels.
struct HalfPlane {
    double a = 0, b = 0, c = 0;
    double at(double x, double y) const { return a * x + b * y + c; }
};

struct VisibleRegion {
    bool empty = true;             ///< zero area or nothing in front of the eye
    std::vector<HalfPlane> planes; ///< three edges, then near, far and w ≥ ε
};

/// The set of window points onto which a point of the triangle with
/// w ≥ ε and −w ≤ z ≤ w projects (with a positive w).
VisibleRegion visibleRegion(const std::array<float, 4>& c0, const std::array<float, 4>& c1,
                            const std::array<float, 4>& c2, const rast::Viewport& viewport);

enum class PixelClass { Inside, Boundary, Outside };

/// Inside: the centre is at least `margin` pixels inside every half-plane;
/// Outside: at least `margin` outside one of them; Boundary otherwise.
PixelClass classify(const VisibleRegion& region, int px, int py, double margin);

/// The same for a convex polygon given by its window-space vertices (either winding).
PixelClass classifyPolygon(const std::vector<std::array<double, 2>>& polygon, int px, int py, double margin);

} // namespace tessera::test
