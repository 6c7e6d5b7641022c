// The lighting reference (see LightingReference.h). The equation, as §2.12.1 of
// the OpenGL ES 1.1 specification states it for the primary colour c of a
// vertex with eye-space position V and normal n:
//
//   c = e_cm
//     + a_cm · a_cs
//     + Σ_{i=0}^{n−1} (att_i)(spot_i) [ a_cm · a_cli
//                                      + (n ⊙ VP_pli) d_cm · d_cli
//                                      + (f_i)(n ⊙ ĥ_i)^s_rm s_cm · s_cli ]
//
//   ⊙         the dot product clamped at zero: u ⊙ v = max(u · v, 0)
//   VP_pli    the unit vector from V to the light's position P_pli; for a
//             light at infinity (w = 0) the unit vector along P_pli's xyz
//   h_i       VP_pli + VP_e with a local viewer (VP_e the unit vector from V
//             to the eye at (0, 0, 0)), else VP_pli + (0, 0, 1); ĥ_i = h_i/|h_i|
//   f_i       1 if n ⊙ VP_pli ≠ 0, else 0
//   att_i     1/(k0_i + k1_i·‖VP_pli‖ + k2_i·‖VP_pli‖²) for a positional light
//             (‖VP_pli‖ the distance from V to the light), 1 for a directional one
//   spot_i    (P_pliV ⊙ ŝ_dli)^s_rli when c_rli ≠ 180 and P_pliV ⊙ ŝ_dli ≥
//             cos(c_rli), 0 when c_rli ≠ 180 and it is smaller, 1 when c_rli = 180
//             (P_pliV the unit vector from the light to V, ŝ_dli the normalized
//             spot direction)
//
// The alpha of c is the alpha of d_cm. With GL_COLOR_MATERIAL a_cm and d_cm are
// the current (vertex) colour. With two-sided lighting a back-facing polygon's
// vertices are lit with −n (ES 1.1 has a single material for both faces).
#include "support/LightingReference.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tessera::test {

namespace {

double dot(const RefVec3& a, const RefVec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

/// u ⊙ v of §2.12.1.
double clampedDot(const RefVec3& a, const RefVec3& b) { return std::max(dot(a, b), 0.0); }

double length(const RefVec3& v) { return std::sqrt(dot(v, v)); }

/// v/|v|; the zero vector has no direction and stays zero.
RefVec3 normalized(const RefVec3& v) {
    const double l = length(v);
    if (!(l > 0.0)) return {0, 0, 0};
    return {v[0] / l, v[1] / l, v[2] / l};
}

RefVec3 sum(const RefVec3& a, const RefVec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
RefVec3 difference(const RefVec3& a, const RefVec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

double clamp01(double v) { return std::clamp(v, 0.0, 1.0); }

/// Element (row r, column c), 0-based, of a GL column-major matrix.
double element(const rast::Mat4& m, int r, int c) { return m[static_cast<std::size_t>(4 * c + r)]; }

/// The inverse of the upper-left 3×3 of `m` (cofactors over the determinant).
std::array<std::array<double, 3>, 3> inverse3(const rast::Mat4& m) {
    auto a = [&](int r, int c) { return element(m, r, c); };
    // cof[r][c] is the cofactor of a(r, c); inverse = cofᵀ / det.
    std::array<std::array<double, 3>, 3> cof{};
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            const int r1 = (r + 1) % 3, r2 = (r + 2) % 3, c1 = (c + 1) % 3, c2 = (c + 2) % 3;
            cof[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] = a(r1, c1) * a(r2, c2) - a(r1, c2) * a(r2, c1);
        }
    const double det = a(0, 0) * cof[0][0] + a(0, 1) * cof[0][1] + a(0, 2) * cof[0][2];
    std::array<std::array<double, 3>, 3> inv{};
    for (std::size_t r = 0; r < 3; ++r)
        for (std::size_t c = 0; c < 3; ++c) inv[r][c] = cof[c][r] / det;
    return inv;
}

using Rgb = std::array<double, 3>;

Rgb rgb(const rast::Vec4& v) { return {v[0], v[1], v[2]}; }

/// The sum of §2.12.1 for one side: `n` is the normal used (n or −n).
Rgb evaluate(const rast::PipelineState& state, const rast::Uniforms& u, const RefVec3& V, const RefVec3& n,
             const Rgb& acm, const Rgb& dcm) {
    const rast::MaterialParams& m = u.material;
    const Rgb ecm = rgb(m.emission), scm = rgb(m.specular), acs = rgb(u.lightModelAmbient);
    const double srm = m.shininess;

    Rgb c{};
    // e_cm + a_cm · a_cs
    for (std::size_t k = 0; k < 3; ++k) c[k] = ecm[k] + acm[k] * acs[k];

    const int lightCount = std::clamp(state.lightCount, 0, rast::MAX_LIGHTS);
    for (int i = 0; i < lightCount; ++i) {
        const rast::LightParams& L = u.lights[static_cast<std::size_t>(i)];
        const double w = L.position[3];

        // VP_pli and att_i.
        RefVec3 VP;
        double att = 1.0;
        if (w != 0.0) {
            const RefVec3 P = {L.position[0] / w, L.position[1] / w, L.position[2] / w};
            const RefVec3 toLight = difference(P, V);
            const double d = length(toLight); // ‖VP_pli‖
            VP = normalized(toLight);
            const double denominator =
                L.constantAttenuation + L.linearAttenuation * d + L.quadraticAttenuation * d * d;
            // Undefined by the spec when ≤ 0: no contribution (LightingReference.h).
            if (!(denominator > 0.0)) continue;
            att = 1.0 / denominator;
        } else {
            VP = normalized({L.position[0], L.position[1], L.position[2]});
        }

        // spot_i
        double spot = 1.0;
        if (L.spotCutoff != 180.0f) {
            const RefVec3 lightToV = {-VP[0], -VP[1], -VP[2]}; // P_pliV
            const RefVec3 sdli = normalized({L.spotDirection[0], L.spotDirection[1], L.spotDirection[2]});
            const double cosAngle = clampedDot(lightToV, sdli);
            // At c_rli = 90° exactly the comparison is degenerate: every vertex
            // behind the light has P_pliV ⊙ ŝ_dli = 0 = cos(90°). In double
            // cos(90°) ≈ 6·10⁻¹⁷ > 0, so they are outside here (as in Mesa, which
            // compares the unclamped product); in exact arithmetic they would be
            // on the edge, with spot_i = 0^s_rli (1 for s_rli = 0).
            const double cosCutoff = std::cos(double(L.spotCutoff) * std::numbers::pi / 180.0);
            spot = cosAngle >= cosCutoff ? std::pow(cosAngle, double(L.spotExponent)) : 0.0;
        }

        // ĥ_i
        RefVec3 h;
        if (state.localViewer) {
            const RefVec3 VPe = normalized({-V[0], -V[1], -V[2]}); // V towards the eye at the origin
            h = sum(VP, VPe);
        } else {
            h = sum(VP, {0, 0, 1});
        }
        const RefVec3 hHat = normalized(h);

        const double nDotVP = clampedDot(n, VP);
        const double f = nDotVP != 0.0 ? 1.0 : 0.0; // f_i
        // (n ⊙ ĥ)^s_rm, with 0^0 = 1 (std::pow's convention, as GL's).
        const double specular = f * std::pow(clampedDot(n, hHat), srm);

        const Rgb acli = rgb(L.ambient), dcli = rgb(L.diffuse), scli = rgb(L.specular);
        for (std::size_t k = 0; k < 3; ++k)
            c[k] += att * spot * (acm[k] * acli[k] + nDotVP * dcm[k] * dcli[k] + specular * scm[k] * scli[k]);
    }
    return c;
}

} // namespace

RefVec4 referenceEyePosition(const rast::Mat4& modelView, const RefVec4& p) {
    RefVec4 e{};
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) e[static_cast<std::size_t>(r)] += element(modelView, r, c) * p[static_cast<std::size_t>(c)];
    return e;
}

RefVec3 referenceEyeNormal(const rast::Mat4& modelView, const RefVec3& n) {
    // n' = (n_x n_y n_z) · M⁻¹: the row vector times the inverse, i.e. n'_j = Σ_i n_i·(M⁻¹)_ij.
    const auto inv = inverse3(modelView);
    RefVec3 out{};
    for (std::size_t j = 0; j < 3; ++j)
        for (std::size_t i = 0; i < 3; ++i) out[j] += n[i] * inv[i][j];
    return out;
}

RefVec3 referenceLightingNormal(const rast::PipelineState& state, const rast::Uniforms& u, const RefVec3& n1) {
    RefVec3 n = n1;
    if (state.rescaleNormal) {
        // f = 1/sqrt(m31² + m32² + m33²), the third row of M⁻¹.
        const auto inv = inverse3(u.modelView);
        const double f = 1.0 / std::sqrt(inv[2][0] * inv[2][0] + inv[2][1] * inv[2][1] + inv[2][2] * inv[2][2]);
        n = {f * n[0], f * n[1], f * n[2]};
    }
    if (state.normalize) n = normalized(n);
    return n;
}

RefVec4 referenceLighting(const rast::PipelineState& state, const rast::Uniforms& u, const RefVec4& eye,
                          const RefVec3& eyeNormal, const RefVec4& vertexColor, bool backFacing) {
    if (!state.lighting) // §2.12: the colour is the current colour, clamped
        return {clamp01(vertexColor[0]), clamp01(vertexColor[1]), clamp01(vertexColor[2]), clamp01(vertexColor[3])};

    // V as a point: homogeneous eye coordinates divided by w.
    const double w = eye[3] != 0.0 ? eye[3] : 1.0;
    const RefVec3 V = {eye[0] / w, eye[1] / w, eye[2] / w};

    RefVec3 n = referenceLightingNormal(state, u, eyeNormal);
    if (backFacing && state.twoSidedLighting) n = {-n[0], -n[1], -n[2]};

    const Rgb vc = {vertexColor[0], vertexColor[1], vertexColor[2]};
    const Rgb acm = state.colorMaterial ? vc : rgb(u.material.ambient);
    const Rgb dcm = state.colorMaterial ? vc : rgb(u.material.diffuse);
    const double dcmAlpha = state.colorMaterial ? vertexColor[3] : double(u.material.diffuse[3]);

    const Rgb c = evaluate(state, u, V, n, acm, dcm);
    return {clamp01(c[0]), clamp01(c[1]), clamp01(c[2]), clamp01(dcmAlpha)};
}

} // namespace tessera::test
