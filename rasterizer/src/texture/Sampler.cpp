// Texture sampling (see Sampler.h). Texture coordinates map to texel space as
// u = s·w, v = t·h; texel (0, 0) is the first stored row (t = 0).
#include "texture/Sampler.h"

#include <algorithm>
#include <cmath>

namespace tessera::rast {

namespace {

/// Texel index wrap (§3.7.6; MIRRORED_REPEAT from OES_texture_mirrored_repeat,
/// applied per texel index: period 2n, second half reversed).
int wrapIndex(int i, int n, TexWrap mode) noexcept {
    switch (mode) {
    case TexWrap::ClampToEdge: return std::clamp(i, 0, n - 1);
    case TexWrap::MirroredRepeat: {
        int m = i % (2 * n);
        if (m < 0) m += 2 * n;
        return m < n ? m : 2 * n - 1 - m;
    }
    case TexWrap::Repeat:
    default: {
        int m = i % n;
        return m < 0 ? m + n : m;
    }
    }
}

/// Keeps a texel-space coordinate finite and far from int overflow; any value
/// beyond ±2^24 texels already addresses an arbitrary texel after wrapping.
float sanitize(float u) noexcept {
    if (!(u == u)) return 0.0f; // NaN
    return std::clamp(u, -16777216.0f, 16777216.0f);
}

const std::uint8_t* texel(const MipLevel& lv, int x, int y) noexcept {
    return lv.texels.data() +
           (static_cast<std::size_t>(y) * static_cast<std::size_t>(lv.width) + static_cast<std::size_t>(x)) * 4;
}

void sampleLevel(const MipLevel& lv, bool linear, TexWrap ws, TexWrap wt, float s, float t,
                 float out[4]) noexcept {
    const float u = sanitize(s * static_cast<float>(lv.width));
    const float v = sanitize(t * static_cast<float>(lv.height));
    constexpr float INV255 = 1.0f / 255.0f;
    if (!linear) {
        // NEAREST: i = wrap(⌊u⌋), j = wrap(⌊v⌋).
        const int i = wrapIndex(static_cast<int>(std::floor(u)), lv.width, ws);
        const int j = wrapIndex(static_cast<int>(std::floor(v)), lv.height, wt);
        const std::uint8_t* p = texel(lv, i, j);
        for (int c = 0; c < 4; ++c) out[c] = static_cast<float>(p[c]) * INV255;
        return;
    }
    // LINEAR: bilinear around (u − ½, v − ½), each of the four texels wrapped.
    const float uf = u - 0.5f, vf = v - 0.5f;
    const float fu = std::floor(uf), fv = std::floor(vf);
    const float a = uf - fu, b = vf - fv;
    const int i0 = static_cast<int>(fu), j0 = static_cast<int>(fv);
    const int x0 = wrapIndex(i0, lv.width, ws), x1 = wrapIndex(i0 + 1, lv.width, ws);
    const int y0 = wrapIndex(j0, lv.height, wt), y1 = wrapIndex(j0 + 1, lv.height, wt);
    const std::uint8_t* t00 = texel(lv, x0, y0);
    const std::uint8_t* t10 = texel(lv, x1, y0);
    const std::uint8_t* t01 = texel(lv, x0, y1);
    const std::uint8_t* t11 = texel(lv, x1, y1);
    const float w00 = (1 - a) * (1 - b), w10 = a * (1 - b), w01 = (1 - a) * b, w11 = a * b;
    for (int c = 0; c < 4; ++c)
        out[c] = (w00 * t00[c] + w10 * t10[c] + w01 * t01[c] + w11 * t11[c]) * INV255;
}

} // namespace

float computeLod(const Texture& tex, float dsdx, float dtdx, float dsdy, float dtdy) noexcept {
    const MipLevel& base = tex.level(0);
    const float w = static_cast<float>(base.width), h = static_cast<float>(base.height);
    const float dudx = dsdx * w, dvdx = dtdx * h, dudy = dsdy * w, dvdy = dtdy * h;
    const float rho = std::max(std::sqrt(dudx * dudx + dvdx * dvdx), std::sqrt(dudy * dudy + dvdy * dvdy));
    const float lambda = lodLog2(rho); // ρ = 0 → −∞: magnification
    if (std::isnan(lambda)) return 0.0f;
    return std::clamp(lambda, -1000.0f, 1000.0f);
}

namespace {

/// §3.7.7's filtering over one mip chain (`levels[0 … count−1]`).
void sampleChain(const MipLevel* levels, int count, const TextureUnitState& unit, TexWrap ws, TexWrap wt, float s,
                 float t, float lambda, float out[4]) noexcept {
    const TexFilter filter = lambda > 0.0f ? unit.minFilter : unit.magFilter;
    const int q = count - 1; // the last level of the chain
    switch (filter) {
    case TexFilter::Nearest:
    case TexFilter::Linear:
        sampleLevel(levels[0], filter == TexFilter::Linear, ws, wt, s, t, out);
        return;
    case TexFilter::NearestMipmapNearest:
    case TexFilter::LinearMipmapNearest: {
        // §3.7.7: d = 0 for λ ≤ ½, else ⌈λ + ½⌉ − 1, clamped to q.
        int d = 0;
        if (lambda > 0.5f) d = std::min(static_cast<int>(std::ceil(lambda + 0.5f)) - 1, q);
        sampleLevel(levels[d], filter == TexFilter::LinearMipmapNearest, ws, wt, s, t, out);
        return;
    }
    case TexFilter::NearestMipmapLinear:
    case TexFilter::LinearMipmapLinear:
    default: {
        // §3.7.7: d1 = ⌊λ⌋, d2 = d1 + 1, both clamped to q; blend by frac(λ).
        const bool linear = filter == TexFilter::LinearMipmapLinear;
        const float l = std::max(lambda, 0.0f);
        if (l >= static_cast<float>(q)) {
            sampleLevel(levels[q], linear, ws, wt, s, t, out);
            return;
        }
        const int d1 = static_cast<int>(std::floor(l));
        const float f = l - static_cast<float>(d1);
        float c1[4], c2[4];
        sampleLevel(levels[d1], linear, ws, wt, s, t, c1);
        sampleLevel(levels[d1 + 1], linear, ws, wt, s, t, c2);
        for (int c = 0; c < 4; ++c) out[c] = (1.0f - f) * c1[c] + f * c2[c];
        return;
    }
    }
}

/// (sc, tc) and the major-axis component of r on `face` (table 3.19).
void faceAxes(int face, float rx, float ry, float rz, float& sc, float& tc, float& ma) noexcept {
    switch (face) {
    case 0: sc = -rz; tc = -ry; ma = rx; break;  // +X
    case 1: sc = rz; tc = -ry; ma = rx; break;   // −X
    case 2: sc = rx; tc = rz; ma = ry; break;    // +Y
    case 3: sc = rx; tc = -rz; ma = ry; break;   // −Y
    case 4: sc = rx; tc = -ry; ma = rz; break;   // +Z
    default: sc = -rx; tc = -ry; ma = rz; break; // −Z
    }
}

/// s = (sc/|ma| + 1)/2, t = (tc/|ma| + 1)/2; |ma| = 0 (or non-finite input) gives the centre.
void projectOnFace(int face, float rx, float ry, float rz, float& s, float& t) noexcept {
    float sc, tc, ma;
    faceAxes(face, rx, ry, rz, sc, tc, ma);
    const float m = std::fabs(ma);
    if (!(m > 0.0f) || !std::isfinite(m)) {
        s = t = 0.5f;
        return;
    }
    s = 0.5f * (sc / m + 1.0f);
    t = 0.5f * (tc / m + 1.0f);
    if (!std::isfinite(s)) s = 0.5f; // NaN from an infinite sc/tc
    if (!std::isfinite(t)) t = 0.5f;
}

} // namespace

void sampleTexture(const Texture& tex, const TextureUnitState& unit, float s, float t,
                   float lambda, float out[4]) noexcept {
    sampleChain(&tex.level(0), tex.levelCount(), unit, unit.wrapS, unit.wrapT, s, t, lambda, out);
}

CubeFaceCoord cubeFaceCoord(float rx, float ry, float rz) noexcept {
    const float ax = std::fabs(rx), ay = std::fabs(ry), az = std::fabs(rz);
    CubeFaceCoord c;
    // Largest magnitude; ties prefer x, then y (NaN compares false: falls to z or x).
    if (ax >= ay && ax >= az) c.face = rx < 0.0f ? 1 : 0;
    else if (ay >= az) c.face = ry < 0.0f ? 3 : 2;
    else c.face = rz < 0.0f ? 5 : 4;
    if (!(ax >= 0.0f) || !(ay >= 0.0f) || !(az >= 0.0f)) c.face = 0; // any NaN: +X centre
    projectOnFace(c.face, rx, ry, rz, c.s, c.t);
    return c;
}

float computeCubeLod(const Texture& tex, const float r[4][3]) noexcept {
    const int face = cubeFaceCoord(r[0][0], r[0][1], r[0][2]).face;
    float s[3], t[3];
    for (int p = 0; p < 3; ++p) projectOnFace(face, r[p][0], r[p][1], r[p][2], s[p], t[p]);
    return computeLod(tex, s[1] - s[0], t[1] - t[0], s[2] - s[0], t[2] - t[0]);
}

void sampleCube(const Texture& tex, const TextureUnitState& unit, float rx, float ry, float rz, float lambda,
                float out[4]) noexcept {
    const CubeFaceCoord c = cubeFaceCoord(rx, ry, rz);
    sampleChain(&tex.faceLevel(c.face, 0), tex.levelCount(), unit, TexWrap::ClampToEdge, TexWrap::ClampToEdge, c.s,
                c.t, lambda, out);
}

} // namespace tessera::rast
