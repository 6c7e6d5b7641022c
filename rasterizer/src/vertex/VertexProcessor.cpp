// Vertex stage (see VertexProcessor.h). Matrices are GL column-major:
// element (row r, column c) is m[4·c + r].
#include "vertex/VertexProcessor.h"

#include <rasterizer/FogFunction.h>

#include <cmath>

namespace tessera::rast {

namespace {

void mulMat4(const Mat4& m, const float v[4], float out[4]) noexcept {
    for (int r = 0; r < 4; ++r)
        out[r] = m[static_cast<std::size_t>(r)] * v[0] + m[static_cast<std::size_t>(4 + r)] * v[1] +
                 m[static_cast<std::size_t>(8 + r)] * v[2] + m[static_cast<std::size_t>(12 + r)] * v[3];
}

/// Reads up to 4 components of vertex i, filling GL's defaults (0, 0, 0, 1).
void fetch(const VertexStream& s, int i, int maxComponents, float out[4]) noexcept {
    out[0] = out[1] = out[2] = 0.0f;
    out[3] = 1.0f;
    const int n = s.components < maxComponents ? s.components : maxComponents;
    const int stride = s.stride > 0 ? s.stride : s.components;
    const float* p = s.data + static_cast<std::ptrdiff_t>(i) * stride;
    for (int k = 0; k < n; ++k) out[k] = p[k];
}

/// The normal matrix: the inverse transpose of the model-view's upper 3×3
/// (§2.12.1, "Normal Transformation"), as row-major n[r][c]. For a singular
/// matrix the inverse does not exist; we use the cofactor matrix (adj^T, the
/// inverse transpose times det), which keeps the limiting direction and stays
/// finite. With GL_NORMALIZE on (the default) the difference vanishes.
void normalMatrix(const Mat4& m, float n[3][3]) noexcept {
    auto a = [&](int r, int c) { return m[static_cast<std::size_t>(4 * c + r)]; };
    // Cofactors C_rc of the 3×3 block; (A^-1)^T = C / det.
    n[0][0] = a(1, 1) * a(2, 2) - a(1, 2) * a(2, 1);
    n[0][1] = a(1, 2) * a(2, 0) - a(1, 0) * a(2, 2);
    n[0][2] = a(1, 0) * a(2, 1) - a(1, 1) * a(2, 0);
    n[1][0] = a(0, 2) * a(2, 1) - a(0, 1) * a(2, 2);
    n[1][1] = a(0, 0) * a(2, 2) - a(0, 2) * a(2, 0);
    n[1][2] = a(0, 1) * a(2, 0) - a(0, 0) * a(2, 1);
    n[2][0] = a(0, 1) * a(1, 2) - a(0, 2) * a(1, 1);
    n[2][1] = a(0, 2) * a(1, 0) - a(0, 0) * a(1, 2);
    n[2][2] = a(0, 0) * a(1, 1) - a(0, 1) * a(1, 0);
    const float det = a(0, 0) * n[0][0] + a(0, 1) * n[0][1] + a(0, 2) * n[0][2];
    if (det != 0.0f && std::isfinite(det)) {
        const float inv = 1.0f / det;
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) n[r][c] *= inv;
    }
}

float clamp01(float v) noexcept { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; }

} // namespace

void VertexProcessor::begin(const DrawCommand& cmd, const bool activeUnits[MAX_TEXTURE_UNITS]) {
    mCmd = &cmd;
    for (int t = 0; t < MAX_TEXTURE_UNITS; ++t) mActive[t] = activeUnits[t];
    const int count = cmd.vertices.vertexCount > 0 ? cmd.vertices.vertexCount : 0;
    mVertices.resize(static_cast<std::size_t>(count));
    if (cmd.state.lighting) {
        prepareLighting(cmd.state, cmd.uniforms, mLighting);
        normalMatrix(cmd.uniforms.modelView, mNormalMatrix);
    }
}

void VertexProcessor::run(int first, int last) noexcept {
    const DrawCommand& cmd = *mCmd;
    const VertexInput& in = cmd.vertices;
    const PipelineState& st = cmd.state;
    const Uniforms& u = cmd.uniforms;
    const bool* activeUnits = mActive;
    const auto& nm = mNormalMatrix;

    const bool lighting = st.lighting;
    const bool twoSided = lighting && st.twoSidedLighting;
    const bool perPixel = lighting && perPixelLighting(st); // the fragments light
    // GL_RESCALE_NORMAL (§2.12.1): f = 1/|third row of M⁻¹| = 1/|third column of
    // the normal matrix|; normalizing supersedes it.
    float rescale = 1.0f;
    if (lighting && st.rescaleNormal && !st.normalize) {
        const float len2 = nm[0][2] * nm[0][2] + nm[1][2] * nm[1][2] + nm[2][2] * nm[2][2];
        if (len2 > 0.0f && std::isfinite(len2)) rescale = 1.0f / std::sqrt(len2);
    }
    const float currentColor[4] = {u.color[0], u.color[1], u.color[2], u.color[3]};
    const float currentNormal[4] = {u.normal[0], u.normal[1], u.normal[2], 0.0f};

    for (int i = first; i < last; ++i) {
        ShadedVertex& v = mVertices[static_cast<std::size_t>(i)];
        for (float& a : v.attr) a = 0.0f;

        // Position: object → eye → clip (§2.10).
        float obj[4], eye[4];
        fetch(in.position, i, 4, obj);
        mulMat4(u.modelView, obj, eye);
        mulMat4(u.projection, eye, v.clip);
        for (int k = 0; k < 4; ++k) v.eye[k] = eye[k];

        // Point size (OES_point_size_array): the stream's first component, else the
        // current size; attenuation is applied by point setup (PointLineSetup.cpp).
        if (in.pointSize.data) {
            float ps[4];
            fetch(in.pointSize, i, 1, ps);
            v.pointSize = ps[0];
        } else {
            v.pointSize = u.pointSize;
        }

        // Colour: the colour stream (missing alpha = 1) or the current colour.
        float color[4];
        if (in.color.data) {
            fetch(in.color, i, 4, color);
        } else {
            for (int k = 0; k < 4; ++k) color[k] = currentColor[k];
        }

        if (lighting) {
            float nObj[4];
            if (in.normal.data) {
                fetch(in.normal, i, 3, nObj);
            } else {
                for (int k = 0; k < 3; ++k) nObj[k] = currentNormal[k];
            }
            float n[3];
            for (int r = 0; r < 3; ++r)
                n[r] = rescale * (nm[r][0] * nObj[0] + nm[r][1] * nObj[1] + nm[r][2] * nObj[2]);
            if (st.normalize) {
                const float len2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
                // A zero normal stays zero (and a non-finite one becomes zero):
                // never divide by zero, never produce NaN.
                if (len2 > 0.0f && std::isfinite(len2)) {
                    const float inv = 1.0f / std::sqrt(len2);
                    for (float& c : n) c *= inv;
                } else {
                    n[0] = n[1] = n[2] = 0.0f;
                }
            }
            if (perPixel) {
                for (int k = 0; k < 3; ++k) v.attr[ATTR_NORMAL + k] = n[k];
                for (int k = 0; k < 4; ++k) v.attr[ATTR_COLOR + k] = v.attr[ATTR_BACK_COLOR + k] = clamp01(color[k]);
            } else {
                lightVertex(mLighting, eye, n, color, v.attr + ATTR_COLOR,
                            twoSided ? v.attr + ATTR_BACK_COLOR : nullptr);
            }
        } else {
            for (int k = 0; k < 4; ++k) v.attr[ATTR_COLOR + k] = clamp01(color[k]);
        }

        // Texture coordinates (§2.10.2): texture matrix · (s, t, r, q).
        for (int t = 0; t < MAX_TEXTURE_UNITS; ++t) {
            if (!activeUnits[t]) continue;
            float tc[4], out[4];
            if (in.texCoords[static_cast<std::size_t>(t)].data) {
                fetch(in.texCoords[static_cast<std::size_t>(t)], i, 4, tc);
            } else {
                tc[0] = tc[1] = tc[2] = 0.0f;
                tc[3] = 1.0f;
            }
            mulMat4(u.textureMatrices[static_cast<std::size_t>(t)], tc, out);
            v.attr[ATTR_TEX + 3 * t + 0] = out[0];
            v.attr[ATTR_TEX + 3 * t + 1] = out[1];
            v.attr[ATTR_TEX + 3 * t + 2] = out[3];
        }

        // The eye position as a point (radial fog, per-pixel lighting) and the fog
        // distance (§3.8): |z_eye| (GL's approximation of the Euclidean distance)
        // or radial; with fogPerVertex the factor itself. Radial in double: its
        // squares overflow float long before the coordinates do.
        const float iw = (eye[3] != 0.0f && eye[3] != 1.0f) ? 1.0f / eye[3] : 1.0f;
        for (int k = 0; k < 3; ++k) v.attr[ATTR_EYE + k] = eye[k] * iw;
        const float dist = st.fogDistance == FogDistance::Radial
                               ? radialDistance(v.attr[ATTR_EYE], v.attr[ATTR_EYE + 1], v.attr[ATTR_EYE + 2])
                               : std::fabs(v.attr[ATTR_EYE + 2]);
        v.attr[ATTR_FOG] = st.fogPerVertex ? fogFactor(st.fog, dist, u.fogStart, u.fogEnd, u.fogDensity) : dist;
    }
}

} // namespace tessera::rast
