// The reference rasterizer (see ReferenceRasterizer.h). Every function here is
// written for clarity, not speed: no incremental stepping, no shared state.
#include "support/ReferenceRasterizer.h"

#include <algorithm>
#include <cmath>

namespace tessera::test {

namespace {

/// (b − a) × (p − a), y down: positive when p is to the right of a→b on screen
/// for a clockwise-on-screen triangle.
std::int64_t orient(FixedPoint a, FixedPoint b, FixedPoint p) {
    return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

FixedPoint pixelCentre(int px, int py) {
    return {std::int64_t{px} * REF_FIXED_ONE + REF_FIXED_ONE / 2, std::int64_t{py} * REF_FIXED_ONE + REF_FIXED_ONE / 2};
}

struct Vec3 {
    double x, y, z;
};
Vec3 cross(Vec3 u, Vec3 v) { return {u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x}; }
double dot(Vec3 u, Vec3 v) { return u.x * v.x + u.y * v.y + u.z * v.z; }
Vec3 scaled(Vec3 u, double s) { return {u.x * s, u.y * s, u.z * s}; }
Vec3 plus(Vec3 u, Vec3 v) { return {u.x + v.x, u.y + v.y, u.z + v.z}; }

} // namespace

long CoverageMap::covered() const {
    return static_cast<long>(std::count_if(counts_.begin(), counts_.end(), [](int c) { return c != 0; }));
}

int CoverageMap::maxCount() const { return counts_.empty() ? 0 : *std::max_element(counts_.begin(), counts_.end()); }

std::int64_t snapToFixed(double windowCoord) {
    return static_cast<std::int64_t>(std::floor(windowCoord * static_cast<double>(REF_FIXED_ONE) + 0.5));
}

FixedPoint snapWindow(double x, double y) { return {snapToFixed(x), snapToFixed(y)}; }

WindowVertex clipToWindow(const std::array<float, 4>& clip, const rast::Viewport& vp) {
    // glViewport: the centre and half-extent of the viewport rectangle.
    const double halfW = 0.5 * vp.width, halfH = 0.5 * vp.height;
    const double cx = vp.x + halfW, cy = vp.y + halfH;
    auto clamp01 = [](float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; };
    const double n = clamp01(vp.depthNear), f = clamp01(vp.depthFar);
    const double w = std::max(clip[3], static_cast<float>(REF_CLIP_W_EPSILON));
    const double iw = 1.0 / w;
    const double xn = clip[0] * iw, yn = clip[1] * iw, zn = clip[2] * iw;
    WindowVertex v;
    v.p = {snapToFixed(cx + halfW * xn), snapToFixed(cy - halfH * yn)};
    v.z = std::clamp(n + 0.5 * (f - n) * (zn + 1.0), 0.0, 1.0);
    v.invW = iw;
    return v;
}

std::array<float, 4> windowToClip(double x, double y, const rast::Viewport& vp, float z) {
    const double halfW = 0.5 * vp.width, halfH = 0.5 * vp.height;
    return {static_cast<float>((x - (vp.x + halfW)) / halfW), static_cast<float>(((vp.y + halfH) - y) / halfH), z, 1.0f};
}

std::int64_t doubledArea(FixedPoint a, FixedPoint b, FixedPoint c) { return orient(a, b, c); }

bool ownsPixel(FixedPoint a, FixedPoint b, FixedPoint c, int px, int py) {
    const std::int64_t area = orient(a, b, c);
    if (area == 0) return false;
    const FixedPoint v[3] = {a, b, c};
    const FixedPoint p = pixelCentre(px, py);
    for (int i = 0; i < 3; ++i) {
        const FixedPoint u = v[i], w = v[(i + 1) % 3], third = v[(i + 2) % 3];
        std::int64_t e = orient(u, w, p);
        if (area < 0) e = -e; // interior positive whatever the winding
        if (e > 0) continue;
        if (e < 0) return false;
        // Exactly on the edge: owned iff it is a top or a left edge.
        bool owns;
        if (u.y == w.y) {
            owns = third.y > u.y; // top: horizontal with the triangle below (y down)
        } else {
            // Left: stepping from the edge towards +x enters the triangle, i.e.
            // +x and the third vertex lie on the same side of the edge line.
            const std::int64_t sideOfPlusX = -(w.y - u.y); // orient(u, w, u + (1, 0))
            owns = (sideOfPlusX > 0) == (orient(u, w, third) > 0);
        }
        if (!owns) return false;
    }
    return true;
}

void rasterizeExact(FixedPoint a, FixedPoint b, FixedPoint c, const PixelBox& clip, CoverageMap& out) {
    if (orient(a, b, c) == 0) return;
    // A generous box of candidate pixels (one extra pixel each side); ownsPixel decides.
    auto lo = [](std::int64_t v) { return static_cast<int>(std::clamp<std::int64_t>(v / REF_FIXED_ONE - 2, -1, 1 << 20)); };
    auto hi = [](std::int64_t v) { return static_cast<int>(std::clamp<std::int64_t>(v / REF_FIXED_ONE + 2, -1, 1 << 20)); };
    const int x0 = std::max({clip.x0, 0, lo(std::min({a.x, b.x, c.x}))});
    const int x1 = std::min({clip.x1, out.width() - 1, hi(std::max({a.x, b.x, c.x}))});
    const int y0 = std::max({clip.y0, 0, lo(std::min({a.y, b.y, c.y}))});
    const int y1 = std::min({clip.y1, out.height() - 1, hi(std::max({a.y, b.y, c.y}))});
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x)
            if (ownsPixel(a, b, c, x, y)) out.add(x, y);
}

std::array<double, 3> barycentricAt(FixedPoint a, FixedPoint b, FixedPoint c, int px, int py) {
    const FixedPoint p = pixelCentre(px, py);
    const double area = static_cast<double>(orient(a, b, c));
    // λa is the sub-triangle opposite a, (b, c, p), over the whole.
    return {static_cast<double>(orient(b, c, p)) / area, static_cast<double>(orient(c, a, p)) / area,
            static_cast<double>(orient(a, b, p)) / area};
}

double depthAt(const WindowVertex& a, const WindowVertex& b, const WindowVertex& c, int px, int py) {
    const auto l = barycentricAt(a.p, b.p, c.p, px, py);
    return l[0] * a.z + l[1] * b.z + l[2] * c.z;
}

double perspectiveAt(const WindowVertex& a, const WindowVertex& b, const WindowVertex& c,
                     const std::array<double, 3>& values, int px, int py) {
    const auto l = barycentricAt(a.p, b.p, c.p, px, py);
    const double q0 = l[0] * a.invW, q1 = l[1] * b.invW, q2 = l[2] * c.invW;
    return (q0 * values[0] + q1 * values[1] + q2 * values[2]) / (q0 + q1 + q2);
}

VisibleRegion visibleRegion(const std::array<float, 4>& c0, const std::array<float, 4>& c1,
                            const std::array<float, 4>& c2, const rast::Viewport& vp) {
    // A window point with NDC (X, Y) is P = (X, Y, 1). A point Σ αi Vi of the
    // triangle (αi ≥ 0, Σ αi = 1; Vi = (xi, yi, wi)) projects onto it with w > 0
    // iff Σ αi Vi = λ·P with λ > 0, i.e. α = λ·adj(M)·P / det M with M = [V0 V1 V2].
    // So, with ei(P) = P·(Vj × Vk) and s = sign(det M): inside ⇔ s·ei(P) ≥ 0 for
    // all i. A clip plane with value di at vertex i holds at that point iff
    // s·Σ di·ei(P) ≥ 0. Every condition is a line in the plane of P.
    VisibleRegion region;
    const std::array<float, 4>* c[3] = {&c0, &c1, &c2};
    Vec3 V[3];
    for (int i = 0; i < 3; ++i) V[i] = {(*c[i])[0], (*c[i])[1], (*c[i])[3]};
    const Vec3 L[3] = {cross(V[1], V[2]), cross(V[2], V[0]), cross(V[0], V[1])};
    const double det = dot(V[0], L[0]);
    if (det == 0.0 || !std::isfinite(det)) return region;
    const double s = det > 0 ? 1.0 : -1.0;

    std::vector<Vec3> ndcPlanes;
    for (const Vec3& l : L) ndcPlanes.push_back(scaled(l, s));
    // near z + w ≥ 0, far w − z ≥ 0, w − ε ≥ 0
    for (int plane = 0; plane < 3; ++plane) {
        Vec3 h{0, 0, 0};
        for (int i = 0; i < 3; ++i) {
            const double z = (*c[i])[2], w = (*c[i])[3];
            const double d = plane == 0 ? z + w : plane == 1 ? w - z : w - REF_CLIP_W_EPSILON;
            h = plus(h, scaled(L[i], d));
        }
        ndcPlanes.push_back(scaled(h, s));
    }

    // NDC → window: X = (x − cx)/halfW, Y = (cy − y)/halfH.
    const double halfW = 0.5 * vp.width, halfH = 0.5 * vp.height;
    const double cx = vp.x + halfW, cy = vp.y + halfH;
    region.empty = false;
    for (const Vec3& h : ndcPlanes) {
        HalfPlane hp{h.x / halfW, -h.y / halfH, h.z - h.x * cx / halfW + h.y * cy / halfH};
        const double len = std::hypot(hp.a, hp.b);
        if (!(len > 0.0) || !std::isfinite(len)) {
            if (!(hp.c >= 0.0)) region.empty = true; // a constant condition that fails
            continue;
        }
        region.planes.push_back({hp.a / len, hp.b / len, hp.c / len});
    }
    return region;
}

PixelClass classify(const VisibleRegion& region, int px, int py, double margin) {
    if (region.empty) return PixelClass::Outside;
    const double x = px + 0.5, y = py + 0.5;
    bool inside = true;
    for (const HalfPlane& h : region.planes) {
        const double d = h.at(x, y);
        if (d <= -margin) return PixelClass::Outside;
        if (d < margin) inside = false;
    }
    return inside ? PixelClass::Inside : PixelClass::Boundary;
}

PixelClass classifyPolygon(const std::vector<std::array<double, 2>>& poly, int px, int py, double margin) {
    const std::size_t n = poly.size();
    double area = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const auto& p = poly[i];
        const auto& q = poly[(i + 1) % n];
        area += (q[0] - p[0]) * (q[1] + p[1]);
    }
    if (area == 0) return PixelClass::Outside;
    const double x = px + 0.5, y = py + 0.5;
    bool inside = true;
    for (std::size_t i = 0; i < n; ++i) {
        const auto& p = poly[i];
        const auto& q = poly[(i + 1) % n];
        const double dx = q[0] - p[0], dy = q[1] - p[1];
        const double len = std::hypot(dx, dy);
        if (len == 0) continue;
        double d = (dx * (y - p[1]) - dy * (x - p[0])) / len;
        if (area > 0) d = -d;
        if (d <= -margin) return PixelClass::Outside;
        if (d < margin) inside = false;
    }
    return inside ? PixelClass::Inside : PixelClass::Boundary;
}

} // namespace tessera::test
