// EdgeFunction: exact integer edge equations with the top-left fill rule.
// TriangleSetup builds three of them per triangle; TileRasterizer evaluates them
// at pixel centres to decide coverage and hands the raw values to the fragment
// stage as (unnormalised) barycentric coordinates. No floating point here.
//
// Fixed point (SUBPIXEL_BITS = 8, MAX_TARGET_SIZE = 8192, see Limits.h)
// ----------------------------------------------------------------------
// Window coordinates are snapped to 1/256 pixel (round to nearest) and stored as
// int64. The Clipper keeps every vertex inside a guard band of
// |x|, |y| ≤ MAX_VERTEX_COORD_PX = 2^15 pixels, i.e. |v| ≤ 2^23 in fixed units.
// Then, for an edge a→b and a pixel (px, py) with 0 ≤ px, py < 2^13:
//
// | quantity                          | bound             |
// |-----------------------------------|-------------------|
// | b − a (each component)            | 2^24              |
// | C = E at pixel (0, 0)             | 2 · 2^24 · 2^23 = 2^48 |
// | A·px, B·py (steps are ·256)       | 2^24 · 2^8 · 2^13 = 2^45 |
// | E(px, py), 2·area                 | < 2^49            |
//
// so int64 never overflows, with 14 bits to spare. (A 32-bit path for small
// triangles, as llvmpipe has, can be added later behind a benchmark.)
//
// Orientation and the fill rule
// -----------------------------
// Raster space is y-down (row 0 at the top, Surface.h). For an edge a→b let
//     E(p) = (b.x − a.x)(p.y − a.y) − (b.y − a.y)(p.x − a.x)      (b − a) × (p − a)
// Setup orders every triangle so that its doubled signed area (v1−v0)×(v2−v0) is
// positive; then all three E are positive inside. In y-down space a positive
// area means the vertices run clockwise *on screen*: e.g. v0 = (0,0) top-left,
// v1 = (10,0) top-right, v2 = (0,10) bottom-left gives 2·area = +100, and the
// interior point (1,1) has E > 0 for every edge.
//
// The top-left rule (GLES 1.1 §3.5.1 only asks that shared edges are neither
// missed nor drawn twice; D3D's rule is the usual way to guarantee it): a pixel
// centre exactly on an edge (E == 0) belongs to the triangle iff the edge is a
//   * top edge:  exactly horizontal with the interior *below* it (larger y).
//     In the example the edge v0→v1 has dy = 0, dx = +10: interior (y > 0) is
//     below, so top ⇔ dy == 0 && dx > 0. (dy == 0 && dx < 0 is a bottom edge.)
//   * left edge: the interior lies to its right (larger x). E grows with p.x by
//     −dy, so the interior is to the right ⇔ dy < 0 (the edge runs upwards on
//     screen, like v2→v0 in the example).
// For a pair of triangles sharing an edge, the edge runs in opposite directions
// in the two (both are positively oriented), so exactly one of them sees it as
// top-left and a centre on it is drawn exactly once. FillRuleTest proves it
// against an independent reference.
//
// Coverage is tested as E + bias ≥ 0 with bias = 0 for top-left edges and −1
// otherwise (E > 0 ⇔ E − 1 ≥ 0 for integers).
#pragma once

#include <rasterizer/Limits.h>

#include <cstdint>

namespace tessera::rast {

inline constexpr std::int64_t FIXED_ONE = std::int64_t{1} << SUBPIXEL_BITS;
inline constexpr std::int64_t FIXED_HALF = FIXED_ONE / 2;
/// Largest |window coordinate| in pixels setup accepts (see the table above).
inline constexpr double MAX_VERTEX_COORD_PX = 32768.0;
static_assert(MAX_TARGET_SIZE <= 8192 && SUBPIXEL_BITS <= 8,
              "the int64 bounds above assume these limits; redo the table");

/// floor(a / b) for b > 0 (C++ division truncates towards zero): pixel indices
/// from fixed-point coordinates.
constexpr std::int64_t floorDiv(std::int64_t a, std::int64_t b) noexcept {
    std::int64_t q = a / b;
    if ((a % b != 0) && (a < 0)) --q;
    return q;
}

/// True when edge a→b of a positively oriented triangle is a top or left edge.
constexpr bool isTopLeftEdge(std::int64_t dx, std::int64_t dy) noexcept {
    return dy < 0 || (dy == 0 && dx > 0);
}

struct EdgeFunction {
    std::int64_t a = 0;    ///< E step per pixel in x
    std::int64_t b = 0;    ///< E step per pixel in y
    std::int64_t c = 0;    ///< E at the centre of pixel (0, 0)
    std::int64_t bias = 0; ///< 0 (top-left) or −1

    /// E at the centre (px + ½, py + ½) of pixel (px, py), in fixed² units.
    constexpr std::int64_t at(std::int64_t px, std::int64_t py) const noexcept {
        return c + a * px + b * py;
    }
    constexpr bool covers(std::int64_t e) const noexcept { return e + bias >= 0; }
};

/// Edge a→b in fixed-point window coordinates (y-down), for a triangle whose
/// doubled signed area is positive.
constexpr EdgeFunction makeEdge(std::int64_t ax, std::int64_t ay, std::int64_t bx,
                                std::int64_t by) noexcept {
    const std::int64_t dx = bx - ax;
    const std::int64_t dy = by - ay;
    EdgeFunction e;
    // E(p) = dx·(p.y − a.y) − dy·(p.x − a.x), p = (256·px + 128, 256·py + 128)
    e.a = -dy * FIXED_ONE;
    e.b = dx * FIXED_ONE;
    e.c = dx * (FIXED_HALF - ay) - dy * (FIXED_HALF - ax);
    e.bias = isTopLeftEdge(dx, dy) ? 0 : -1;
    return e;
}

} // namespace tessera::rast
