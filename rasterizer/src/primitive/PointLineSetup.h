// PointLineSetup: assembly, clipping and setup of points and lines (GLES 1.1
// §2.6.1, §3.3, §3.4, OES_point_size_array, OES_point_sprite, point parameters).
// Both are reduced to pairs of SetupTriangle with integer corners in the same
// 1/256-pixel fixed point as triangles, so the tiles rasterize them with the
// exact edge functions and the top-left fill rule, and nothing downstream (bins,
// traversal, fragment stage) knows they were points or lines.
// Called by Rasterizer::draw() on the submitting thread, after the vertex stage.
//
// Points (§3.3), as implemented
// -----------------------------
// * size: the vertex's size (stream or Uniforms::pointSize); derived =
//   clamp(size·sqrt(1/(a + b·d + c·d²)), pointSizeMin, pointSizeMax), d = the
//   Euclidean eye distance |eye.xyz / eye.w|. A non-finite or ≤ 0 attenuation
//   term leaves the size unattenuated.
// * fade: width = max(derived, threshold); when derived < threshold the point's
//   alpha is multiplied by (derived / threshold)² (§3.3 permits this only with
//   multisampling; we have none and always apply it). Deviation: the fade scales
//   the primary colour's alpha (before texturing and fog), not the final
//   fragment alpha.
// * rasterized side s = clamp(floor(width + ½), 1, MAX_POINT_SIZE).
// * square: pixel columns floor(x_w − (s − 1)/2) … + s − 1, the same for rows,
//   with x_w, y_w the snapped window centre. This is §3.3's rule — odd s centres
//   the square on (floor(x_w) + ½, floor(y_w) + ½), even s on
//   (floor(x_w + ½), floor(y_w + ½)) — evaluated in our y-down raster space, so
//   for rows it differs from GL's y-up statement only when y_w is exactly on a
//   tie (a pixel edge for odd s, a pixel centre for even s).
// * clipping: a point is kept whole or dropped by its centre: near, far, w ≥ ε,
//   the view volume's sides |x|, |y| ≤ w, and the user planes (§2.11). Its
//   fragments are then limited to viewport ∩ scissor like every primitive here
//   (GL would also draw the parts outside the viewport but inside the window).
// * sprites (PipelineState::pointSprite, unit coordReplace): s = ½ + (x − x_w)/size,
//   t = ½ + (y − y_w)/size at pixel centre (x, y) of our y-down raster, size the
//   width above (unrounded). So t = 0 on the *top* row, which is
//   OES_point_sprite's t = ½ − (y_f + ½ − y_w)/size in GL's lower-left window
//   space; with GLTF-MAPPING's "texcoord (0, 0) is the first row", the texture's
//   first row appears on the sprite's top row (upright). q = 1; the texture
//   matrix is not applied to replaced coordinates.
// * depth: the centre's window z for every fragment; no polygon offset.
//
// Lines (§3.4), as implemented
// ----------------------------
// Every line, width 1 included, is the spec's wide-line parallelogram (§3.4.2),
// not the diamond-exit rule: with w = clamp(floor(width + ½), 1, MAX_LINE_WIDTH)
// and snapped endpoints a, b, an x-major segment (|Δx| ≥ |Δy|) is the
// parallelogram a ± (0, w/2), b ± (0, w/2); a y-major one a ± (w/2, 0),
// b ± (w/2, 0). It is split into two triangles along a diagonal and rasterized
// with the triangle fill rule. Consequences:
// * a pixel is drawn iff its centre is inside the parallelogram or on a top or
//   left edge; width 1 gives exactly one pixel per column (x-major) or row
//   (y-major) over [a, b) in the major axis, the end at the smaller coordinate
//   included. This differs from diamond exit only at the endpoints and on ties.
// * the result does not depend on the segment's direction;
// * in a strip or loop, two consecutive segments with the same major axis that
//   continue in the same direction share their end edge exactly, so the joint
//   pixels are drawn once (no gap, no double). Where the major axis changes or
//   the strip turns back, pixels at the joint may be drawn twice or missed, as
//   §3.4.2 allows for wide lines.
// * attributes and depth are the linear function with the endpoint values at
//   both corners of each end: constant along the minor axis (the wide-line
//   rule's "as the centre fragment"); perspective-correct like triangles.
// * flat shading uses the segment's second vertex (§2.13.7), also for the
//   closing segment of a loop (its second vertex is vertex 0).
// * clipping in homogeneous space (Clipper.h clipLine): near, far, w ≥ ε, the
//   guard band and the user planes, cut points from the canonical direction.
#pragma once

#include "bin/DrawState.h"
#include "bin/Scene.h"
#include "setup/TriangleSetup.h"
#include "vertex/ShadedVertex.h"

#include <rasterizer/DrawCommand.h>
#include <rasterizer/Rasterizer.h>

namespace tessera::rast {

/// True for Points, Lines, LineStrip and LineLoop.
constexpr bool isPointOrLine(Primitive p) noexcept {
    return p == Primitive::Points || p == Primitive::Lines || p == Primitive::LineStrip ||
           p == Primitive::LineLoop;
}

/// The derived point size of §3.3 (before the fade threshold and rounding).
float derivedPointSize(float size, const float eye[4], const Uniforms& u) noexcept;

/// Assembles, clips, sets up and bins every point or line segment of `cmd`
/// (whose primitive isPointOrLine()), counting them in `stats`.
void drawPointsAndLines(const DrawCommand& cmd, const DrawState& ds, const ShadedVertex* verts,
                        const ViewportTransform& vt, const PixelRect& clipRect, Scene& scene,
                        FrameStats& stats);

} // namespace tessera::rast
