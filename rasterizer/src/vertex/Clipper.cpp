// Sutherland–Hodgman clipping in homogeneous space (see Clipper.h).
#include "vertex/Clipper.h"

#include <cstring>

namespace tessera::rast {

namespace {

constexpr int PLANE_COUNT = 7;

/// Signed distance of v to plane p; ≥ 0 is inside. The guard-band planes scale w.
float distance(const ShadedVertex& v, int plane, float gx, float gy) noexcept {
    const float x = v.clip[0], y = v.clip[1], z = v.clip[2], w = v.clip[3];
    switch (plane) {
    case 0: return z + w;                  // near:  z ≥ −w
    case 1: return w - z;                  // far:   z ≤  w
    case 2: return w - CLIP_W_EPSILON;     // w ≥ ε (points at or behind the eye)
    case 3: return x + gx * w;             // left guard band
    case 4: return gx * w - x;             // right
    case 5: return y + gy * w;             // bottom
    default: return gy * w - y;            // top
    }
}

bool lexLess(const ShadedVertex& p, const ShadedVertex& q) noexcept {
    for (int i = 0; i < 4; ++i) {
        if (p.clip[i] < q.clip[i]) return true;
        if (p.clip[i] > q.clip[i]) return false;
    }
    return false;
}

/// The point where edge (p, q) crosses the plane, from the canonical endpoint.
void intersect(const ShadedVertex& p0, const ShadedVertex& q0, int plane, float gx, float gy,
               ShadedVertex& out) noexcept {
    const bool swap = lexLess(q0, p0);
    const ShadedVertex& p = swap ? q0 : p0;
    const ShadedVertex& q = swap ? p0 : q0;
    const float dp = distance(p, plane, gx, gy), dq = distance(q, plane, gx, gy);
    // dp and dq have opposite signs (or one is zero), so |dp − dq| > 0 and t ∈ [0, 1].
    const float t = dp / (dp - dq);
    for (int i = 0; i < 4; ++i) out.clip[i] = p.clip[i] + t * (q.clip[i] - p.clip[i]);
    for (int i = 0; i < ATTR_COUNT; ++i) out.attr[i] = p.attr[i] + t * (q.attr[i] - p.attr[i]);
    // Put the vertex exactly on the w plane: round-off must not leave w < ε,
    // which setup relies on for 1/w.
    if (plane == 2) out.clip[3] = CLIP_W_EPSILON;
}

} // namespace

ClipResult clipTriangle(const ShadedVertex& a, const ShadedVertex& b, const ShadedVertex& c,
                        float guardX, float guardY, ShadedVertex out[MAX_CLIP_VERTICES],
                        int& count) noexcept {
    const ShadedVertex* tri[3] = {&a, &b, &c};
    unsigned outsideAny = 0, outsideAll = (1u << PLANE_COUNT) - 1;
    for (const ShadedVertex* v : tri) {
        unsigned code = 0;
        for (int p = 0; p < PLANE_COUNT; ++p)
            if (distance(*v, p, guardX, guardY) < 0.0f) code |= 1u << p;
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

    for (int p = 0; p < PLANE_COUNT; ++p) {
        if (!(outsideAny & (1u << p))) continue;
        int m = 0;
        for (int i = 0; i < n; ++i) {
            const ShadedVertex& cur = src[i];
            const ShadedVertex& nxt = src[(i + 1) % n];
            const float dc = distance(cur, p, guardX, guardY);
            const float dn = distance(nxt, p, guardX, guardY);
            if (dc >= 0.0f) dst[m++] = cur;
            if ((dc >= 0.0f) != (dn >= 0.0f) && m < MAX_CLIP_VERTICES)
                intersect(cur, nxt, p, guardX, guardY, dst[m++]);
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

} // namespace tessera::rast
