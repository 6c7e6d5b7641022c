// Triangle setup: from three clipped ShadedVertex to a SetupTriangle ready for
// binning — viewport transform, snapping to the 1/256 sub-pixel grid, facing and
// culling, the three fixed-point EdgeFunction, the pixel bounding box (already
// trimmed by target and scissor), depth with polygon offset, and the per-vertex
// varyings the fragment stage interpolates. Runs on the thread calling draw();
// the result lives in the frame arena. Does not rasterize and touches no pixel.
#pragma once

#include "bin/Arena.h"
#include "bin/DrawState.h"
#include "setup/EdgeFunction.h"
#include "vertex/ShadedVertex.h"

#include <rasterizer/Surface.h>

namespace tessera::rast {

/// Pixel rectangle, inclusive bounds; empty when x0 > x1 or y0 > y1.
struct PixelRect {
    int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
    bool empty() const noexcept { return x0 > x1 || y0 > y1; }
};

PixelRect intersect(const PixelRect& a, const PixelRect& b) noexcept;
/// The rectangle of a GL scissor box (x, y, w, h; origin top-left) ∩ the target.
PixelRect scissorRect(bool enabled, const int box[4], int width, int height) noexcept;

/// The viewport transform (GLES 1.1 §2.11.1) and the guard band derived from it.
struct ViewportTransform {
    double centerX = 0, centerY = 0;  ///< window coords of NDC (0, 0)
    double halfW = 0, halfH = 0;      ///< NDC y = +1 maps to centerY − halfH (top row)
    double zNear = 0, zHalfRange = 0; ///< z_w = zNear + zHalfRange·(z_ndc + 1)
    float guardX = 1, guardY = 1;     ///< clip x/y planes: |x| ≤ guardX·w
    bool empty = true;                ///< zero-sized viewport: nothing is drawn
};

/// Clamps the viewport to x, y ∈ [−MAX_TARGET_SIZE, MAX_TARGET_SIZE], sizes to
/// [0, MAX_TARGET_SIZE], depth range to [0, 1] (glDepthRangef clamps, §2.11.1),
/// and picks the guard band so every vertex inside it has window coordinates
/// within ±MAX_VERTEX_COORD_PX with a 1/16 margin for the clipper's round-off.
ViewportTransform makeViewportTransform(const Viewport& viewport) noexcept;

/// A triangle ready for the tiles. Vertex i is opposite edge i; the set-up order
/// may differ from the submitted order (setup makes the area positive).
struct SetupTriangle {
    const DrawState* draw = nullptr;
    PixelRect bounds;               ///< candidate pixels: bbox ∩ scissor ∩ target
    EdgeFunction edge[3];
    double invArea2 = 0;            ///< 1 / (2·area) in fixed² units
    double z[3] = {};               ///< window depth per vertex
    double depthOffset = 0;         ///< glPolygonOffset, §3.5.5
    float invW[3] = {};             ///< 1 / w_clip per vertex
    float flatColor[4] = {};        ///< colour when shading is flat (provoking vertex)
    bool backFacing = false;        ///< selects the back stencil state; points and lines are front
    const float* varyings = nullptr; ///< 3 × draw->varyingCount floats, vertex-major
};

/// The fixed-point core shared by triangle, point and line setup: the vertex
/// order that makes the doubled area positive, the candidate pixels (box of the
/// pixel centres that can be covered, ∩ clipRect) and the three edge functions.
struct OrientedTriangle {
    int order[3] = {0, 1, 2}; ///< set-up vertex i is input vertex order[i]
    PixelRect bounds;
    EdgeFunction edge[3];
    double invArea2 = 0;      ///< 1 / |2·area| in fixed² units
};

/// Orients the snapped triangle (fx, fy) of doubled signed area `area2` ≠ 0.
/// `margin` (fixed units) widens the candidate box for samples off the centre
/// (raster/SamplePattern.h: MAX_SAMPLE_OFFSET with per-sample coverage, else 0).
/// Returns false when no candidate pixel remains inside clipRect.
bool orientTriangle(const std::int64_t fx[3], const std::int64_t fy[3], std::int64_t area2,
                    const PixelRect& clipRect, std::int64_t margin, OrientedTriangle& out) noexcept;

/// The candidate-box margin a draw needs (see orientTriangle).
std::int64_t sampleMargin(const DrawState& draw) noexcept;

/// The draw's varyings of one vertex (DrawState's layout), with the back colour
/// when `back` (two-sided lighting of a back face).
void gatherVaryings(const DrawState& draw, const ShadedVertex& v, bool back, float* dst) noexcept;

/// Sets up one triangle. `provoking` holds the front and back colours (8 floats)
/// of the primitive's provoking vertex for flat shading. Returns null when the
/// triangle is culled: zero area, facing culled, or no candidate pixel.
const SetupTriangle* setupTriangle(const ViewportTransform& vt, const PixelRect& clipRect,
                                   const DrawState& draw, const ShadedVertex& v0,
                                   const ShadedVertex& v1, const ShadedVertex& v2,
                                   const float provoking[8], Arena& arena) noexcept;

} // namespace tessera::rast
