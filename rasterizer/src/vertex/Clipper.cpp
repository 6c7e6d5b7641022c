// Sutherland–Hodgman clipping in homogeneous space (see Clipper.h). User clip
// planes (§2.11) are evaluated on the eye position, which is interpolated with
// the same parameter as the clip position (both are linear in object space).
#include "vertex/Clipper.h"

#include <cstring>

namespace tessera::rast {

namespace {

struct Planes {
    float gx, gy;
    const UserClipPlanes* user;
};

/// Signed distance of v to plane p; ≥ 0 is inside. The guard-band planes scale w.
/// Evaluated in double: a float sum like x + g·w overflows for |x| near 3e38, and
/// the crossing parameter below needs the distances' full relative precision.
double distance(const ShadedVertex& v, int plane, const Planes& pl) noexcept {
    const double x = v.clip[0], y = v.clip[1], z = v.clip[2], w = v.clip[3];
    switch (plane) {
    case 0: return z + w;                  // near:  z ≥ −w
    case 1: return w - z;                  // far:   z ≤  w
    case 2: return w - CLIP_W_EPSILON;     // w ≥ ε (points at or behind the eye)
    case 3: return x + double(pl.gx) * w;  // left guard band
    case 4: return double(pl.gx) * w - x;  // right
    case 5: return y + double(pl.gy) * w;  // bottom
    case 6: return double(pl.gy) * w - y;  // top
    default: {                             // user plane (§2.11): (a, b, c, d)·eye ≥ 0
        const float* p = pl.user->plane[plane - 7];
        return double(p[0]) * v.eye[0] + double(p[1]) * v.eye[1] + double(p[2]) * v.eye[2] +
               double(p[3]) * v.eye[3];
    }
    }
}

/// Planes that need testing: the seven fixed ones and the enabled user planes.
unsigned activePlanes(const UserClipPlanes* user) noexcept {
    unsigned m = (1u << 7) - 1;
    if (user) m |= (user->mask & ((1u << MAX_CLIP_PLANES) - 1)) << 7;
    return m;
}

unsigned outcode(const ShadedVertex& v, unsigned active, const Planes& pl) noexcept {
    unsigned code = 0;
    for (int p = 0; p < CLIP_PLANE_COUNT; ++p)
        if ((active & (1u << p)) && distance(v, p, pl) < 0.0) code |= 1u << p;
    return code;
}

/// in + s·(out − in) for every interpolated field, in double, rounded once.
void lerp(const ShadedVertex& in, const ShadedVertex& out, double t, ShadedVertex& r) noexcept {
    auto mix = [t](float a, float b) { return static_cast<float>(a + t * (double(b) - double(a))); };
    for (int i = 0; i < 4; ++i) r.clip[i] = mix(in.clip[i], out.clip[i]);
    for (int i = 0; i < 4; ++i) r.eye[i] = mix(in.eye[i], out.eye[i]);
    r.pointSize = mix(in.pointSize, out.pointSize);
    for (int i = 0; i < ATTR_COUNT; ++i) r.attr[i] = mix(in.attr[i], out.attr[i]);
}

/// The point where edge (in, out) crosses `plane`, `in` being the endpoint inside
/// it (distance ≥ 0) and `out` the one outside (< 0).
///
/// Why from the inside endpoint: it is canonical — whether a vertex is inside a
/// plane depends on the vertex alone, so the two triangles (or line segments)
/// sharing an edge start from the same endpoint and produce bit-identical new
/// vertices (watertight). And it is accurate: s = d_in / (d_in − d_out) ∈ [0, 1)
/// is small exactly when `out` is far away, so in + s·(out − in) adds a term of
/// moderate size to a moderate point, where starting from a huge outside vertex
/// (1e30) would cancel to nothing (the NonFinite stability tests hold this).
void intersect(const ShadedVertex& in, const ShadedVertex& out, int plane, const Planes& pl,
               ShadedVertex& r) noexcept {
    const double di = distance(in, plane, pl), dout = distance(out, plane, pl);
    const double t = di / (di - dout); // di ≥ 0 > dout, so di − dout > 0 and t ∈ [0, 1)
    lerp(in, out, t, r);
    // Put the vertex exactly on the w plane: round-off must not leave w < ε,
    // which setup relies on for 1/w.
    if (plane == 2) r.clip[3] = CLIP_W_EPSILON;
}

} // namespace

ClipResult clipTriangle(const ShadedVertex& a, const ShadedVertex& b, const ShadedVertex& c,
                        float guardX, float guardY, ShadedVertex out[MAX_CLIP_VERTICES],
                        int& count, const UserClipPlanes* user) noexcept {
    const Planes pl{guardX, guardY, user};
    const unsigned active = activePlanes(user);
    const ShadedVertex* tri[3] = {&a, &b, &c};
    unsigned outsideAny = 0, outsideAll = active;
    for (const ShadedVertex* v : tri) {
        const unsigned code = outcode(*v, active, pl);
        outsideAny |= code;
        outsideAll &= code;
    }
    count = 0;
    if (outsideAll != 0) return ClipResult::Outside; // all three beyond one plane
    if (outsideAny == 0) return ClipResult::Inside;

    // Ping-pong between two polygon buffers, one plane at a time.
    ShadedVertex bufA[MAX_CLIP_VERTICES], bufB[MAX_CLIP_VERTICES];
    ShadedVertex* src = bufA;
    ShadedVertex* dst = bufB;
    int n = 3;
    for (int i = 0; i < 3; ++i) src[i] = *tri[i];

    for (int p = 0; p < CLIP_PLANE_COUNT; ++p) {
        if (!(outsideAny & (1u << p))) continue;
        int m = 0;
        for (int i = 0; i < n; ++i) {
            const ShadedVertex& cur = src[i];
            const ShadedVertex& nxt = src[(i + 1) % n];
            const double dc = distance(cur, p, pl);
            const double dn = distance(nxt, p, pl);
            if (dc >= 0.0 && m < MAX_CLIP_VERTICES) dst[m++] = cur;
            if ((dc >= 0.0) != (dn >= 0.0) && m < MAX_CLIP_VERTICES) {
                if (dc >= 0.0) intersect(cur, nxt, p, pl, dst[m++]);
                else intersect(nxt, cur, p, pl, dst[m++]);
            }
        }
        n = m;
        ShadedVertex* t = src;
        src = dst;
        dst = t;
        if (n < 3) return ClipResult::Outside;
    }
    std::memcpy(out, src, sizeof(ShadedVertex) * static_cast<std::size_t>(n));
    count = n;
    return ClipResult::Clipped;
}

ClipResult clipLine(const ShadedVertex& a, const ShadedVertex& b, float guardX, float guardY,
                    ShadedVertex out[2], const UserClipPlanes* user) noexcept {
    const Planes pl{guardX, guardY, user};
    const unsigned active = activePlanes(user);
    const unsigned ca = outcode(a, active, pl), cb = outcode(b, active, pl);
    if (ca & cb) return ClipResult::Outside;
    if ((ca | cb) == 0) return ClipResult::Inside;

    // One plane at a time, as the polygon clipper does: an endpoint outside a
    // plane is replaced by the crossing computed from the endpoint inside it, so
    // a segment and the triangles around it cut a shared edge identically.
    out[0] = a;
    out[1] = b;
    for (int k = 0; k < CLIP_PLANE_COUNT; ++k) {
        if (!((ca | cb) & (1u << k))) continue;
        const bool in0 = distance(out[0], k, pl) >= 0.0, in1 = distance(out[1], k, pl) >= 0.0;
        if (!in0 && !in1) return ClipResult::Outside;
        if (in0 && in1) continue;
        ShadedVertex cut;
        if (in0) intersect(out[0], out[1], k, pl, cut);
        else intersect(out[1], out[0], k, pl, cut);
        out[in0 ? 1 : 0] = cut;
    }
    return ClipResult::Clipped;
}

bool clipPoint(const ShadedVertex& v, const UserClipPlanes* user) noexcept {
    // The view volume itself (guard band factor 1), then the user planes.
    const Planes pl{1.0f, 1.0f, user};
    return outcode(v, activePlanes(user), pl) == 0;
}

} // namespace tessera::rast
