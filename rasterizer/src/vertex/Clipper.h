// Clipper: homogeneous-space clipping of triangles, lines and points (GLES 1.1
// §2.11, §2.13.8). Always clips against near (z ≥ −w), far (z ≤ w), w ≥ ε and
// the enabled user clip planes ((a, b, c, d)·eye ≥ 0, planes given in eye
// space); clips against x/y only at the guard band (|x| ≤ g·w), and only when a
// vertex leaves it, so on-screen edges are never cut and shared edges stay exact.
// Points are not cut: clipPoint() keeps or drops a point by its centre (§2.11).
// Called by the Rasterizer's draw loop (triangles) and by PointLineSetup (points,
// lines) between VertexProcessor and setup. Does not test facing, snap or rasterize.
#pragma once

#include "vertex/ShadedVertex.h"

namespace tessera::rast {

/// Planes: near, far, w ≥ ε, four guard-band sides and MAX_CLIP_PLANES user planes;
/// each plane adds at most one vertex to a convex polygon.
inline constexpr int CLIP_PLANE_COUNT = 7 + MAX_CLIP_PLANES;
inline constexpr int MAX_CLIP_VERTICES = 3 + CLIP_PLANE_COUNT;

/// Smallest w kept (the plane w ≥ CLIP_W_EPSILON). Only matters for degenerate
/// projections; with near/far clipping w ≥ 0 already holds.
inline constexpr float CLIP_W_EPSILON = 1.0f / (1 << 20);

/// The enabled user clip planes of a draw (§2.11), eye space.
struct UserClipPlanes {
    unsigned mask = 0;                     ///< bit i: plane i enabled
    float plane[MAX_CLIP_PLANES][4] = {};  ///< (a, b, c, d)
};

enum class ClipResult { Inside, Clipped, Outside };

/// Clips triangle (a, b, c). Inside: nothing was cut, `out` is untouched.
/// Clipped: `out[0, count)` is a convex polygon (count ≥ 3) in the input winding,
/// to be fanned from out[0]. Outside: nothing remains.
///
/// Each intersection is computed, in double, from the edge's endpoint that is
/// inside the plane — canonical, since inside-ness depends on the vertex alone —
/// so two triangles that share an edge produce bit-identical new vertices on it
/// (watertight), and a huge outside vertex cannot cancel the result.
ClipResult clipTriangle(const ShadedVertex& a, const ShadedVertex& b, const ShadedVertex& c,
                        float guardX, float guardY, ShadedVertex out[MAX_CLIP_VERTICES],
                        int& count, const UserClipPlanes* user = nullptr) noexcept;

/// Clips segment (a, b) against the same planes. Inside: `out` untouched.
/// Clipped: out[0] → out[1] is the kept part, in the input direction; an endpoint
/// that was inside is copied bit for bit. Planes are applied one at a time with
/// the same inside-endpoint rule, so the segment (b, a) yields bit-identical cut
/// points and agrees with the triangle clipper on shared edges.
ClipResult clipLine(const ShadedVertex& a, const ShadedVertex& b, float guardX, float guardY,
                    ShadedVertex out[2], const UserClipPlanes* user = nullptr) noexcept;

/// True when the point's centre is inside near, far, w ≥ ε, the view volume's
/// x/y sides (|x|, |y| ≤ w — a point is clipped by its centre like a vertex,
/// §2.11) and every enabled user plane.
bool clipPoint(const ShadedVertex& v, const UserClipPlanes* user = nullptr) noexcept;

} // namespace tessera::rast
