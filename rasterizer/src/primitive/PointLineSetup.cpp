// Points and lines (see PointLineSetup.h for the rules implemented).
#include "primitive/PointLineSetup.h"

#include "vertex/Clipper.h"

#include <algorithm>
#include <cmath>

namespace tessera::rast {

namespace {


/// Window position of a clipped vertex, snapped like TriangleSetup does.
struct WindowVertex {
    std::int64_t x, y; ///< 1/256 pixel, y down
    double z;          ///< window depth, clamped to [0, 1]
    float invW;
};

std::int64_t snap(double v) noexcept {
    constexpr double LIMIT = MAX_VERTEX_COORD_PX * static_cast<double>(FIXED_ONE);
    const double f = std::clamp(std::floor(v * static_cast<double>(FIXED_ONE) + 0.5), -LIMIT, LIMIT);
    return static_cast<std::int64_t>(f);
}

WindowVertex toWindow(const ViewportTransform& vt, const ShadedVertex& v) noexcept {
    const double w = std::max(v.clip[3], CLIP_W_EPSILON);
    const double iw = 1.0 / w;
    WindowVertex o;
    o.x = snap(vt.centerX + vt.halfW * (v.clip[0] * iw));
    o.y = snap(vt.centerY - vt.halfH * (v.clip[1] * iw)); // NDC y = +1 → top row
    o.z = std::clamp(vt.zNear + vt.zHalfRange * (v.clip[2] * iw + 1.0), 0.0, 1.0);
    o.invW = static_cast<float>(iw);
    return o;
}

bool finite(const ShadedVertex& v) noexcept {
    return std::isfinite(v.clip[0]) && std::isfinite(v.clip[1]) && std::isfinite(v.clip[2]) &&
           std::isfinite(v.clip[3]);
}

/// A triangle from fixed-point corners; `var[i]` are corner i's varyings
/// (ds.varyingCount floats, arena-owned). Null when the area is zero or no
/// candidate pixel remains. Same box, edge and orientation rules as setupTriangle().
const SetupTriangle* setupFixed(const DrawState& ds, const PixelRect& clipRect, const std::int64_t px[3],
                                const std::int64_t py[3], const double z[3], const float invW[3],
                                const float* const var[3], const float flat[4], Arena& arena) noexcept {
    const std::int64_t area2 = (px[1] - px[0]) * (py[2] - py[0]) - (py[1] - py[0]) * (px[2] - px[0]);
    if (area2 == 0) return nullptr;
    OrientedTriangle ot;
    if (!orientTriangle(px, py, area2, clipRect, sampleMargin(ds), ot)) return nullptr;
    const int* order = ot.order;

    SetupTriangle* tri = arena.make<SetupTriangle>();
    tri->draw = &ds;
    tri->bounds = ot.bounds;
    for (int i = 0; i < 3; ++i) tri->edge[i] = ot.edge[i];
    tri->invArea2 = ot.invArea2;
    tri->depthOffset = 0.0; // polygon offset applies to polygons only (§3.5.5)
    for (int c = 0; c < 4; ++c) tri->flatColor[c] = flat[c];
    const int n = ds.varyingCount;
    float* out = arena.makeArray<float>(static_cast<std::size_t>(3 * n));
    for (int i = 0; i < 3; ++i) {
        tri->z[i] = z[order[i]];
        tri->invW[i] = invW[order[i]];
        for (int k = 0; k < n; ++k) out[i * n + k] = var[order[i]][k];
    }
    tri->varyings = out;
    return tri;
}

/// Bins the quad p0 p1 p2 p3 (convex, in order) as triangles (p0, p1, p2) and
/// (p0, p2, p3); returns the bin entries made.
int binQuad(const DrawState& ds, const PixelRect& clipRect, const std::int64_t qx[4], const std::int64_t qy[4],
            const double qz[4], const float qw[4], float* const qv[4], const float flat[4], Scene& scene) {
    int entries = 0;
    const int tris[2][3] = {{0, 1, 2}, {0, 2, 3}};
    for (const auto& t : tris) {
        const std::int64_t x[3] = {qx[t[0]], qx[t[1]], qx[t[2]]};
        const std::int64_t y[3] = {qy[t[0]], qy[t[1]], qy[t[2]]};
        const double z[3] = {qz[t[0]], qz[t[1]], qz[t[2]]};
        const float w[3] = {qw[t[0]], qw[t[1]], qw[t[2]]};
        const float* const v[3] = {qv[t[0]], qv[t[1]], qv[t[2]]};
        if (const SetupTriangle* tri = setupFixed(ds, clipRect, x, y, z, w, v, flat, scene.arena()))
            entries += scene.binTriangle(tri);
    }
    return entries;
}

/// One point (§3.3); returns the bin entries made.
int drawPoint(const DrawState& ds, const Uniforms& u, const ShadedVertex& v, const ViewportTransform& vt,
              const PixelRect& clipRect, Scene& scene) {
    if (!clipPoint(v, &ds.clipPlanes)) return 0;
    const WindowVertex c = toWindow(vt, v);

    const float derived = derivedPointSize(v.pointSize, v.eye, u);
    const float threshold = u.pointFadeThresholdSize;
    float width = derived, fade = 1.0f;
    if (derived < threshold) {
        width = threshold;
        const float r = derived / threshold;
        fade = r * r;
    }
    if (!(width > 0.0f)) width = 1.0f;
    const auto side = static_cast<std::int64_t>(
        std::clamp(std::floor(static_cast<double>(width) + 0.5), 1.0, static_cast<double>(MAX_POINT_SIZE)));

    // First column/row floor(x_w − (s − 1)/2), in 1/256 pixel: (s − 1)/2 px = (s − 1)·128.
    const std::int64_t px0 = floorDiv(c.x - (side - 1) * FIXED_HALF, FIXED_ONE);
    const std::int64_t py0 = floorDiv(c.y - (side - 1) * FIXED_HALF, FIXED_ONE);
    const std::int64_t X0 = px0 * FIXED_ONE, X1 = (px0 + side) * FIXED_ONE;
    const std::int64_t Y0 = py0 * FIXED_ONE, Y1 = (py0 + side) * FIXED_ONE;
    const std::int64_t qx[4] = {X0, X1, X1, X0};
    const std::int64_t qy[4] = {Y0, Y0, Y1, Y1};

    ShadedVertex faded = v;
    faded.attr[ATTR_COLOR + 3] *= fade;
    const int n = ds.varyingCount;
    float* qv[4];
    const bool sprite = ds.state.pointSprite;
    const double cx = static_cast<double>(c.x) / FIXED_ONE, cy = static_cast<double>(c.y) / FIXED_ONE;
    for (int k = 0; k < 4; ++k) {
        qv[k] = scene.arena().makeArray<float>(static_cast<std::size_t>(n));
        gatherVaryings(ds, faded, false, qv[k]);
        if (!sprite) continue;
        // OES_point_sprite coordinates at this corner: linear across the square,
        // so the fragment stage's interpolation reproduces them at every centre.
        const double ox = static_cast<double>(qx[k]) / FIXED_ONE, oy = static_cast<double>(qy[k]) / FIXED_ONE;
        for (int t = 0; t < MAX_TEXTURE_UNITS; ++t) {
            const int off = ds.texOffset[t];
            if (off < 0 || !ds.state.textureUnits[static_cast<std::size_t>(t)].coordReplace) continue;
            qv[k][off + 0] = static_cast<float>(0.5 + (ox - cx) / width);
            qv[k][off + 1] = static_cast<float>(0.5 + (oy - cy) / width);
            qv[k][off + 2] = 1.0f;
        }
    }
    const double qz[4] = {c.z, c.z, c.z, c.z};
    const float qw[4] = {c.invW, c.invW, c.invW, c.invW};
    return binQuad(ds, clipRect, qx, qy, qz, qw, qv, faded.attr + ATTR_COLOR, scene);
}

/// One line segment a → b (§3.4); `provoking` is b before clipping.
int drawLine(const DrawState& ds, const Uniforms& u, const ShadedVertex& a0, const ShadedVertex& b0,
             const ViewportTransform& vt, const PixelRect& clipRect, Scene& scene) {
    ShadedVertex cut[2];
    const ClipResult r = clipLine(a0, b0, vt.guardX, vt.guardY, cut, &ds.clipPlanes);
    if (r == ClipResult::Outside) return 0;
    const ShadedVertex& a = r == ClipResult::Inside ? a0 : cut[0];
    const ShadedVertex& b = r == ClipResult::Inside ? b0 : cut[1];
    const WindowVertex wa = toWindow(vt, a), wb = toWindow(vt, b);
    const std::int64_t dx = wb.x - wa.x, dy = wb.y - wa.y;
    if (dx == 0 && dy == 0) return 0;

    const float lw = std::isfinite(u.lineWidth) ? u.lineWidth : 1.0f;
    const auto width = static_cast<std::int64_t>(
        std::clamp(std::floor(static_cast<double>(lw) + 0.5), 1.0, static_cast<double>(MAX_LINE_WIDTH)));
    const std::int64_t half = width * FIXED_HALF; // w/2 pixels, exact in 1/256
    const bool xMajor = (dx < 0 ? -dx : dx) >= (dy < 0 ? -dy : dy);
    const std::int64_t hx = xMajor ? 0 : half, hy = xMajor ? half : 0;
    const std::int64_t qx[4] = {wa.x - hx, wb.x - hx, wb.x + hx, wa.x + hx};
    const std::int64_t qy[4] = {wa.y - hy, wb.y - hy, wb.y + hy, wa.y + hy};
    const double qz[4] = {wa.z, wb.z, wb.z, wa.z};
    const float qw[4] = {wa.invW, wb.invW, wb.invW, wa.invW};
    const int n = ds.varyingCount;
    float* va = scene.arena().makeArray<float>(static_cast<std::size_t>(n));
    float* vb = scene.arena().makeArray<float>(static_cast<std::size_t>(n));
    gatherVaryings(ds, a, false, va);
    gatherVaryings(ds, b, false, vb);
    float* qv[4] = {va, vb, vb, va};
    // Provoking vertex: the segment's second vertex as submitted (§2.13.7).
    return binQuad(ds, clipRect, qx, qy, qz, qw, qv, b0.attr + ATTR_COLOR, scene);
}

} // namespace

float derivedPointSize(float size, const float eye[4], const Uniforms& u) noexcept {
    double ex = eye[0], ey = eye[1], ez = eye[2];
    if (eye[3] != 0.0f && eye[3] != 1.0f) {
        ex /= eye[3];
        ey /= eye[3];
        ez /= eye[3];
    }
    const double d = std::sqrt(ex * ex + ey * ey + ez * ez);
    const double a = u.pointDistanceAttenuation[0], b = u.pointDistanceAttenuation[1],
                 c = u.pointDistanceAttenuation[2];
    const double denom = a + b * d + c * d * d;
    double s = size;
    if (denom > 0.0 && std::isfinite(denom)) s *= std::sqrt(1.0 / denom);
    // clamp(…, min, max) as std::clamp would, but never undefined for min > max.
    s = std::max(s, static_cast<double>(u.pointSizeMin));
    s = std::min(s, static_cast<double>(u.pointSizeMax));
    return std::isfinite(s) ? static_cast<float>(s) : 1.0f;
}

void drawPointsAndLines(const DrawCommand& cmd, const DrawState& ds, const ShadedVertex* verts,
                        const ViewportTransform& vt, const PixelRect& clipRect, Scene& scene,
                        FrameStats& stats) {
    const int n = cmd.indexCount > 0 ? cmd.indexCount : 0;
    const auto limit = static_cast<std::uint32_t>(cmd.vertices.vertexCount);
    auto index = [&](int i) -> std::uint32_t {
        return cmd.indices ? cmd.indices[i] : static_cast<std::uint32_t>(i);
    };
    auto valid = [&](std::uint32_t i) { return i < limit && finite(verts[i]); };

    if (cmd.primitive == Primitive::Points) {
        for (int i = 0; i < n; ++i) {
            ++stats.pointsSubmitted;
            const std::uint32_t k = index(i);
            if (!valid(k) || vt.empty) continue;
            const int entries = drawPoint(ds, cmd.uniforms, verts[k], vt, clipRect, scene);
            stats.binEntries += static_cast<std::uint64_t>(entries);
            if (entries > 0) ++stats.pointsDrawn;
        }
        return;
    }

    int segments = 0;
    switch (cmd.primitive) {
    case Primitive::Lines: segments = n / 2; break;
    case Primitive::LineStrip: segments = n >= 2 ? n - 1 : 0; break;
    default: segments = n >= 2 ? n : 0; break; // LineLoop: the strip plus (last, first)
    }
    for (int s = 0; s < segments; ++s) {
        std::uint32_t ia, ib;
        if (cmd.primitive == Primitive::Lines) {
            ia = index(2 * s);
            ib = index(2 * s + 1);
        } else {
            ia = index(s);
            ib = index(s + 1 < n ? s + 1 : 0);
        }
        ++stats.linesSubmitted;
        if (!valid(ia) || !valid(ib) || vt.empty) continue;
        const int entries = drawLine(ds, cmd.uniforms, verts[ia], verts[ib], vt, clipRect, scene);
        stats.binEntries += static_cast<std::uint64_t>(entries);
        if (entries > 0) ++stats.linesDrawn;
    }
}

} // namespace tessera::rast
