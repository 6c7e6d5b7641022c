// Clipper: homogeneous-space polygon clipping of one triangle (GLES 1.1 §2.11,
// §2.13.8). Always clips against near (z ≥ −w), far (z ≤ w) and w ≥ ε; clips
// against x/y only at the guard band (|x| ≤ g·w), and only when a vertex leaves
// it, so on-screen edges are never cut and shared edges stay exact.
// Called by the Rasterizer's draw loop between VertexProcessor and
// TriangleSetup. Does not test facing, snap or rasterize.
#pragma once

#include "vertex/ShadedVertex.h"

namespace tessera::rast {

/// Planes: near, far, w ≥ ε, and four guard-band sides → at most 3 + 7 vertices.
inline constexpr int MAX_CLIP_VERTICES = 3 + 7;

/// Smallest w kept (the plane w ≥ CLIP_W_EPSILON). Only matters for degenerate
/// projections; with near/far clipping w ≥ 0 already holds.
inline constexpr float CLIP_W_EPSILON = 1.0f / (1 << 20);

enum class ClipResult { Inside, Clipped, Outside };

/// Clips triangle (a, b, c). Inside: nothing was cut, `out` is untouched.
/// Clipped: `out[0, count)` is a convex polygon (count ≥ 3) in the input winding,
/// to be fanned from out[0]. Outside: nothing remains.
///
/// Intersections are computed from a canonical direction (from the endpoint
/// whose clip coordinates are lexicographically smaller), so two triangles that
/// share an edge produce bit-identical new vertices on it (watertight).
ClipResult clipTriangle(const ShadedVertex& a, const ShadedVertex& b, const ShadedVertex& c,
                        float guardX, float guardY, ShadedVertex out[MAX_CLIP_VERTICES],
                        int& count) noexcept;

} // namespace tessera::rast
