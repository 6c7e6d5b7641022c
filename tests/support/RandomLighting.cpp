// RandomLighting: see the header. The order of the random draws below is part
// of the tests' inputs (a seed must keep its scene): do not reorder them.
#include "support/RandomLighting.h"

#include <algorithm>
#include <cmath>

namespace tessera::test {

double length(const RefVec3& v) { return std::sqrt(dot(v, v)); }
RefVec3 unit(const RefVec3& v) { return mul(v, 1.0 / length(v)); }

RefVec3 Rng::direction() {
    for (;;) {
        const RefVec3 v = {uni(-1, 1), uni(-1, 1), uni(-1, 1)};
        const double l2 = dot(v, v);
        if (l2 > 0.01 && l2 <= 1.0) return unit(v);
    }
}

rast::Vec4 Rng::color(double lo, double hi, double alpha) {
    // A braced list is evaluated left to right: R, G, then B is drawn.
    return {float(uni(lo, hi)), float(uni(lo, hi)), float(uni(lo, hi)), float(alpha)};
}

// ---------------------------------------------------------------------------

rast::Mat4 Frustum::matrix() const {
    rast::Mat4 m{};
    m[0] = float(n / r);
    m[5] = float(n / t);
    m[10] = float(-(f + n) / (f - n));
    m[11] = -1.0f;
    m[14] = float(-2.0 * f * n / (f - n));
    return m;
}

RefVec3 Frustum::eyeAt(double wx, double wy, double z, int width, int height) const {
    const double ndcX = 2.0 * wx / width - 1.0, ndcY = 1.0 - 2.0 * wy / height;
    return {ndcX * -z * r / n, ndcY * -z * t / n, z};
}

ModelView ModelView::make(const RefVec3& axis, double angle, const RefVec3& scale, const RefVec3& translation) {
    const RefVec3 a = unit(axis);
    const double c = std::cos(angle), s = std::sin(angle), t = 1 - c;
    const double R[3][3] = {{t * a[0] * a[0] + c, t * a[0] * a[1] - s * a[2], t * a[0] * a[2] + s * a[1]},
                            {t * a[0] * a[1] + s * a[2], t * a[1] * a[1] + c, t * a[1] * a[2] - s * a[0]},
                            {t * a[0] * a[2] - s * a[1], t * a[1] * a[2] + s * a[0], t * a[2] * a[2] + c}};
    ModelView mv;
    for (int r = 0; r < 3; ++r)
        for (int col = 0; col < 3; ++col) mv.m[std::size_t(4 * col + r)] = float(R[r][col] * scale[std::size_t(col)]);
    for (int r = 0; r < 3; ++r) mv.m[std::size_t(12 + r)] = float(translation[std::size_t(r)]);
    mv.m[3] = mv.m[7] = mv.m[11] = 0.0f;
    mv.m[15] = 1.0f;
    mv.setInverse();
    return mv;
}

void ModelView::setInverse() {
    auto a = [&](int r, int c) { return double(m[std::size_t(4 * c + r)]); };
    double cof[3][3];
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            const int r1 = (r + 1) % 3, r2 = (r + 2) % 3, c1 = (c + 1) % 3, c2 = (c + 2) % 3;
            cof[r][c] = a(r1, c1) * a(r2, c2) - a(r1, c2) * a(r2, c1);
        }
    const double det = a(0, 0) * cof[0][0] + a(0, 1) * cof[0][1] + a(0, 2) * cof[0][2];
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) inv[r][c] = cof[c][r] / det;
    translation = {a(0, 3), a(1, 3), a(2, 3)};
}

std::array<float, 4> ModelView::objectPosition(const RefVec3& eye) const {
    const RefVec3 d = sub(eye, translation);
    std::array<float, 4> o{0, 0, 0, 1};
    for (int r = 0; r < 3; ++r) o[std::size_t(r)] = float(inv[r][0] * d[0] + inv[r][1] * d[1] + inv[r][2] * d[2]);
    return o;
}

RefVec3 ModelView::objectNormal(const RefVec3& eyeNormal) const {
    RefVec3 n{};
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) n[std::size_t(c)] += double(m[std::size_t(4 * c + r)]) * eyeNormal[std::size_t(r)];
    return n;
}

// ---------------------------------------------------------------------------

void randomAttenuation(Rng& rng, rast::LightParams& L, int patterns) {
    // k0, k1, k2 are drawn whatever the pattern, so that the draws after them
    // do not depend on it.
    const float k0 = float(rng.uni(0.3, 1.5)), k1 = float(rng.uni(0.02, 0.4)), k2 = float(rng.uni(0.002, 0.05));
    const float table[7][3] = {{1, 0, 0},   {k0, k1, k2}, {0, k1, 0}, {0, 0, k2},
                               {0, k1, k2}, {k0, 0, k2},  {k0, k1, 0}};
    const auto& p = table[rng.pick(patterns)];
    L.constantAttenuation = p[0];
    L.linearAttenuation = p[1];
    L.quadraticAttenuation = p[2];
}

rast::LightParams randomLight(Rng& rng, LightKind kind, double strength, const RandomLightLimits& limits) {
    rast::LightParams L;
    L.ambient = rng.color(0, 0.15 * strength);
    L.diffuse = rng.color(0.2 * strength, strength);
    L.specular = rng.color(0.2 * strength, strength);
    if (kind == LightKind::Directional) {
        RefVec3 d = rng.direction();
        d[2] = std::abs(d[2]) + 0.1;          // mostly from the viewer's side
        d = mul(unit(d), rng.uni(0.3, 3.0)); // not unit: GL normalises the direction
        L.position = {float(d[0]), float(d[1]), float(d[2]), 0.0f};
        return L;
    }
    const RefVec3 p = {rng.uni(-4, 4), rng.uni(-4, 4), rng.uni(-13, 1)};
    const double w = std::array<double, 4>{1, 1, 2, 0.5}[std::size_t(rng.pick(4))]; // homogeneous positions
    L.position = {float(p[0] * w), float(p[1] * w), float(p[2] * w), float(w)};
    randomAttenuation(rng, L, limits.attenuationPatterns);
    if (kind == LightKind::Spot) {
        const RefVec3 target = {rng.uni(-2, 2), rng.uni(-2, 2), rng.uni(-10, -3)};
        const RefVec3 d = mul(unit(add(unit(sub(target, p)), mul(rng.direction(), 0.2))), rng.uni(0.5, 2.0));
        L.spotDirection = {float(d[0]), float(d[1]), float(d[2])};
        L.spotCutoff = float(rng.uni(5, limits.maxSpotCutoff));
        switch (rng.pick(4)) {
        case 0: L.spotExponent = 0; break;
        case 1: L.spotExponent = 1; break;
        case 2: L.spotExponent = float(rng.uni(0, 10)); break;
        default: L.spotExponent = float(rng.uni(0, 128)); break;
        }
    }
    return L;
}

float randomShininess(Rng& rng) {
    switch (rng.pick(5)) {
    case 0: return 0.0f;
    case 1: return 1.0f;
    case 2: return 5.0f;
    case 3: return 128.0f;
    default: return float(rng.uni(0, 128));
    }
}

void randomMaterial(Rng& rng, rast::Uniforms& u) {
    u.material.ambient = rng.color(0, 1, 1);
    u.material.diffuse = rng.color(0, 1, rng.uni());
    u.material.specular = rng.color(0, 1, 1);
    u.material.emission = rng.color(0, 0.15, 1);
    u.material.shininess = randomShininess(rng);
    u.lightModelAmbient = rng.color(0, 0.2, 1);
}

RefVec3 lightPoint(const rast::LightParams& L) {
    const double w = L.position[3];
    return {L.position[0] / w, L.position[1] / w, L.position[2] / w};
}

RefVec3 towardsLight(const rast::LightParams& L, const RefVec3& V, double* distance) {
    if (L.position[3] == 0.0f) {
        if (distance) *distance = 0;
        return unit({L.position[0], L.position[1], L.position[2]});
    }
    const RefVec3 d = sub(lightPoint(L), V);
    if (distance) *distance = length(d);
    return unit(d);
}

RefVec3 halfVector(const rast::PipelineState& st, const RefVec3& vp, const RefVec3& V) {
    const RefVec3 toEye = st.localViewer ? unit(mul(V, -1.0)) : RefVec3{0, 0, 1};
    return add(vp, toEye);
}

RefVec3 randomNormal(Rng& rng, const rast::DrawCommand& cmd, const RefVec3& V) {
    const rast::PipelineState& st = cmd.state;
    const int kind = st.lightCount > 0 ? rng.pick(3) : 0;
    if (kind == 0) return rng.direction();
    const rast::LightParams& L = cmd.uniforms.lights[std::size_t(rng.pick(st.lightCount))];
    const RefVec3 vp = towardsLight(L, V);
    if (kind == 1) return unit(add(vp, mul(rng.direction(), 0.6)));
    RefVec3 h = halfVector(st, vp, V);
    if (dot(h, h) < 1e-6) h = vp;
    return unit(add(unit(h), mul(rng.direction(), rng.uni(0, 0.15))));
}

std::vector<std::pair<int, int>> randomPixels(Rng& rng, int width, int height, int count) {
    std::vector<std::pair<int, int>> all;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) all.emplace_back(x, y);
    for (std::size_t i = all.size() - 1; i > 0; --i) std::swap(all[i], all[std::size_t(rng.pick(int(i + 1)))]);
    all.resize(std::size_t(std::min<int>(count, int(all.size()))));
    return all;
}

} // namespace tessera::test
