// Lighting: the GLES 1.1 fixed-function lighting equation (§2.12.1), evaluated
// per vertex in eye space. VertexProcessor calls prepareLighting() once per draw
// and lightVertex() per vertex. Knows nothing of clipping or rasterization; the
// light parameters arrive already in eye space (Uniforms.h).
#pragma once

#include <rasterizer/PipelineState.h>
#include <rasterizer/Uniforms.h>

namespace tessera::rast {

/// Per-draw lighting constants, derived once from the state and uniforms.
struct LightingSetup {
    struct Light {
        bool positional = false;   ///< position.w ≠ 0
        float position[3] = {};    ///< positional: the point; directional: unit VP
        float ambient[4] = {}, diffuse[4] = {}, specular[4] = {};
        bool spot = false;         ///< spotCutoff ≠ 180
        float spotDirection[3] = {}; ///< normalised s_dli
        float spotCosCutoff = -1.0f, spotExponent = 0.0f;
        float k0 = 1.0f, k1 = 0.0f, k2 = 0.0f;
    };
    Light lights[MAX_LIGHTS];
    int lightCount = 0;
    bool localViewer = false;
    bool colorMaterial = false;
    bool twoSided = false;
    float emission[4] = {}, ambient[4] = {}, diffuse[4] = {}, specular[4] = {};
    float shininess = 0.0f;
    float sceneAmbient[4] = {};    ///< a_cs, the light-model ambient
};

/// Whether the fragments light (PipelineState::perPixelLighting): smooth shading only.
inline bool perPixelLighting(const PipelineState& st) noexcept {
    return st.lighting && st.perPixelLighting && st.shadeModel == ShadeModel::Smooth;
}

void prepareLighting(const PipelineState& state, const Uniforms& uniforms, LightingSetup& out) noexcept;

/// Lights one vertex. `eye` is the eye-space position, `normal` the eye-space
/// normal (already normalised when GL_NORMALIZE is on), `vertexColor` the colour
/// that replaces a_cm and d_cm under colorMaterial. Writes the front colour and,
/// when `back` is not null, the back colour computed with −n. Both are clamped to
/// [0, 1]; alpha is the diffuse alpha (§2.12.1).
void lightVertex(const LightingSetup& setup, const float eye[4], const float normal[3],
                 const float vertexColor[4], float front[4], float* back) noexcept;

/// The same equation for one side at eye-space point V (already divided by w)
/// with normal n (the caller negates it for a back face): per-pixel lighting.
void lightPoint(const LightingSetup& setup, const float V[3], const float n[3], const float vertexColor[4],
                float out[4]) noexcept;

} // namespace tessera::rast
