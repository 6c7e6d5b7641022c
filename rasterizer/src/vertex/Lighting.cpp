// The GLES 1.1 lighting equation (§2.12.1, "Lighting Operation"):
//
//   c = e_cm + a_cm·a_cs
//       + Σ_i att_i · spot_i · [ a_cm·a_cli + (n ⊙ VP_i)·d_cm·d_cli
//                               + f_i·(n ⊙ ĥ_i)^s_rm · s_cm·s_cli ]
//
// ⊙ is the dot product clamped at 0; VP_i is the unit vector from the vertex to
// the light (for a directional light, the normalised light direction);
// f_i = 1 if n ⊙ VP_i ≠ 0, else 0; ĥ_i = normalise(VP_i + (0, 0, 1)), or with a
// local viewer normalise(VP_i + normalise(−V)); att_i = 1/(k0 + k1·d + k2·d²)
// for positional lights, 1 for directional ones; spot_i = (−VP_i ⊙ ŝ_dli)^s_rli
// inside the cone, 0 outside, 1 when the cutoff is 180. The alpha of c is the
// alpha of d_cm. Results are clamped to [0, 1] (§2.13.7 clamps colours).
#include "vertex/Lighting.h"

#include <algorithm>
#include <cmath>

namespace tessera::rast {

namespace {

float dot3(const float a[3], const float b[3]) noexcept { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

/// Normalises in place; a zero (or non-finite-length) vector becomes zero.
void normalize3(float v[3]) noexcept {
    const float len2 = dot3(v, v);
    if (len2 > 0.0f && std::isfinite(len2)) {
        const float inv = 1.0f / std::sqrt(len2);
        v[0] *= inv;
        v[1] *= inv;
        v[2] *= inv;
    } else {
        v[0] = v[1] = v[2] = 0.0f;
    }
}

float clamp01(float v) noexcept { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; } // NaN → 0

void copy4(float dst[4], const Vec4& src) noexcept {
    for (int i = 0; i < 4; ++i) dst[i] = src[static_cast<std::size_t>(i)];
}

/// One side (front with n, back with −n) of the equation, RGB only.
void shade(const LightingSetup& s, const float V[3], const float n[3], const float acm[4],
           const float dcm[4], float rgb[3]) noexcept {
    for (int c = 0; c < 3; ++c) rgb[c] = s.emission[c] + acm[c] * s.sceneAmbient[c];
    for (int i = 0; i < s.lightCount; ++i) {
        const LightingSetup::Light& L = s.lights[i];
        float vp[3];
        float att = 1.0f;
        if (L.positional) {
            for (int k = 0; k < 3; ++k) vp[k] = L.position[k] - V[k];
            const float d = std::sqrt(dot3(vp, vp));
            normalize3(vp);
            const float denom = L.k0 + L.k1 * d + L.k2 * d * d;
            // GL leaves a non-positive denominator undefined; we let such a light
            // contribute nothing rather than produce Inf/NaN.
            att = (denom > 0.0f && std::isfinite(denom)) ? 1.0f / denom : 0.0f;
        } else {
            for (int k = 0; k < 3; ++k) vp[k] = L.position[k];
        }
        float spot = 1.0f;
        if (L.spot) {
            const float minusVp[3] = {-vp[0], -vp[1], -vp[2]};
            // The cone test on the unclamped cosine (as Mesa does): a point behind
            // a 90° spot is outside, not lit by 0^0 = 1.
            const float cosAngle = dot3(minusVp, L.spotDirection);
            spot = cosAngle >= L.spotCosCutoff ? std::pow(std::max(cosAngle, 0.0f), L.spotExponent) : 0.0f;
        }
        const float scale = att * spot;
        if (scale == 0.0f) continue;

        const float nDotVp = std::max(dot3(n, vp), 0.0f);
        float specFactor = 0.0f;
        if (nDotVp != 0.0f) { // f_i
            float h[3];
            if (s.localViewer) {
                float toEye[3] = {-V[0], -V[1], -V[2]};
                normalize3(toEye);
                for (int k = 0; k < 3; ++k) h[k] = vp[k] + toEye[k];
            } else {
                h[0] = vp[0];
                h[1] = vp[1];
                h[2] = vp[2] + 1.0f;
            }
            normalize3(h);
            specFactor = std::pow(std::max(dot3(n, h), 0.0f), s.shininess);
        }
        for (int c = 0; c < 3; ++c)
            rgb[c] += scale * (acm[c] * L.ambient[c] + nDotVp * dcm[c] * L.diffuse[c] +
                               specFactor * s.specular[c] * L.specular[c]);
    }
}

} // namespace

void prepareLighting(const PipelineState& state, const Uniforms& u, LightingSetup& out) noexcept {
    out.lightCount = std::clamp(state.lightCount, 0, MAX_LIGHTS);
    out.localViewer = state.localViewer;
    out.colorMaterial = state.colorMaterial;
    out.twoSided = state.twoSidedLighting;
    copy4(out.emission, u.material.emission);
    copy4(out.ambient, u.material.ambient);
    copy4(out.diffuse, u.material.diffuse);
    copy4(out.specular, u.material.specular);
    out.shininess = u.material.shininess;
    copy4(out.sceneAmbient, u.lightModelAmbient);
    for (int i = 0; i < out.lightCount; ++i) {
        const LightParams& p = u.lights[static_cast<std::size_t>(i)];
        LightingSetup::Light& L = out.lights[i];
        L.positional = p.position[3] != 0.0f;
        for (int k = 0; k < 3; ++k) {
            L.position[k] = L.positional ? p.position[static_cast<std::size_t>(k)] / p.position[3]
                                         : p.position[static_cast<std::size_t>(k)];
            L.spotDirection[k] = p.spotDirection[static_cast<std::size_t>(k)];
        }
        if (!L.positional) normalize3(L.position);
        normalize3(L.spotDirection);
        copy4(L.ambient, p.ambient);
        copy4(L.diffuse, p.diffuse);
        copy4(L.specular, p.specular);
        L.spot = p.spotCutoff != 180.0f;
        // In double: cos 90° is then 6e−17, not the float formula's −4e−8.
        L.spotCosCutoff = static_cast<float>(std::cos(double(p.spotCutoff) * 3.14159265358979323846 / 180.0));
        L.spotExponent = p.spotExponent;
        L.k0 = p.constantAttenuation;
        L.k1 = p.linearAttenuation;
        L.k2 = p.quadraticAttenuation;
    }
}

void lightPoint(const LightingSetup& s, const float V[3], const float n[3], const float vertexColor[4],
                float out[4]) noexcept {
    const float* acm = s.colorMaterial ? vertexColor : s.ambient;
    const float* dcm = s.colorMaterial ? vertexColor : s.diffuse;
    float rgb[3];
    shade(s, V, n, acm, dcm, rgb);
    for (int c = 0; c < 3; ++c) out[c] = clamp01(rgb[c]);
    out[3] = clamp01(dcm[3]);
}

void lightVertex(const LightingSetup& s, const float eye[4], const float normal[3],
                 const float vertexColor[4], float front[4], float* back) noexcept {
    // V as a point: divide by w (GL lights homogeneous eye positions).
    float V[3] = {eye[0], eye[1], eye[2]};
    if (eye[3] != 0.0f && eye[3] != 1.0f)
        for (int k = 0; k < 3; ++k) V[k] /= eye[3];
    lightPoint(s, V, normal, vertexColor, front);
    if (back) {
        const float minusN[3] = {-normal[0], -normal[1], -normal[2]};
        lightPoint(s, V, minusN, vertexColor, back);
    }
}

} // namespace tessera::rast
