// Texture: what every texture unit's texture has, whatever its image (M3G 2.0
// splits Texture2D's unit state into this base; Texture2D and TextureCube add
// the images). Filters are GL's min/mag pair (a superset of M3G's level/image
// filter, needed by glTF samplers); setFiltering() sets them the M3G way. Being
// a Transformable, a texture carries its unit's texture matrix (fully
// projective: division by q per fragment). Tessera's additions, which
// GLTF-MAPPING.md §2 `textures` needs: the texture-coordinate set that feeds the
// unit (glTF's texCoord; −1 = the unit's own), texture-coordinate generation,
// and a TextureCombiner replacing the blending function (GL_COMBINE); and two
// inputs the frame compiler recomputes every frame (GLTF-MAPPING.md §2
// `projector`, `bumpLight`; docs/texturing.md): a projector camera that makes
// the texture matrix, and a light whose tangent-space direction becomes the
// primary colour for dot3 bump mapping.
#pragma once

#include <engine/TextureCombiner.h>
#include <engine/Transformable.h>

#include <array>
#include <glm/vec4.hpp>

namespace tessera {

class Camera;
class Light;

class Texture : public Transformable {
public:
    enum Filter {
        FILTER_BASE_LEVEL = 208, FILTER_LINEAR = 209, FILTER_NEAREST = 210,
        // GL's minification filters (Tessera): used with setMinMagFilter
        FILTER_NEAREST_MIPMAP_NEAREST = 211, FILTER_LINEAR_MIPMAP_NEAREST = 212,
        FILTER_NEAREST_MIPMAP_LINEAR = 213, FILTER_LINEAR_MIPMAP_LINEAR = 214
    };
    enum Function { FUNC_ADD = 224, FUNC_BLEND = 225, FUNC_DECAL = 226, FUNC_MODULATE = 227, FUNC_REPLACE = 228 };
    enum Wrap { WRAP_CLAMP = 240, WRAP_REPEAT = 241, WRAP_MIRROR = 242 };
    /// Where the unit's (s, t, r, q) come from (GLTF-MAPPING.md `coordinates`):
    /// TEXCOORD the vertex buffer's set; POSITION the object-space position (x, y, z, 1);
    /// OBJECT_LINEAR / EYE_LINEAR the generation planes dotted with the object- /
    /// eye-space position; SPHERE_MAP, REFLECTION_MAP, NORMAL_MAP GL's, from the
    /// eye-space normal (and eye vector). Generated coordinates then go through the
    /// texture matrix.
    enum Coordinates { TEXCOORD = 0, POSITION, OBJECT_LINEAR, EYE_LINEAR, SPHERE_MAP, REFLECTION_MAP, NORMAL_MAP };

    /// M3G's pair: level filter (BASE_LEVEL, LINEAR, NEAREST) and image filter (LINEAR, NEAREST).
    void setFiltering(Filter levelFilter, Filter imageFilter);
    /// GL's pair: any of the six min filters and NEAREST or LINEAR for magnification.
    void setMinMagFilter(Filter minFilter, Filter magFilter);
    Filter getMinFilter() const noexcept { return minFilter_; }
    Filter getMagFilter() const noexcept { return magFilter_; }

    /// Ignored by cube maps (always clamped to the face's edge, as GL).
    void setWrapping(Wrap s, Wrap t);
    Wrap getWrappingS() const noexcept { return wrapS_; }
    Wrap getWrappingT() const noexcept { return wrapT_; }

    void setBlending(Function f);
    Function getBlending() const noexcept { return function_; }
    void setBlendColor(const glm::vec4& rgba) { blendColor_ = rgba; touch(); }
    const glm::vec4& getBlendColor() const noexcept { return blendColor_; }
    /// A combiner replaces the blending function (null: the function applies).
    /// Its CONSTANT source is the blend colour.
    void setCombiner(Ref<TextureCombiner> c) { combiner_ = std::move(c); touch(); }
    const Ref<TextureCombiner>& getCombiner() const noexcept { return combiner_; }

    void setCoordinateSet(int set) { coordinateSet_ = set; touch(); }
    int getCoordinateSet() const noexcept { return coordinateSet_; }
    void setCoordinateGeneration(Coordinates mode);
    Coordinates getCoordinateGeneration() const noexcept { return coordinates_; }
    /// The s, t, r, q planes of OBJECT_LINEAR (object space) and EYE_LINEAR (eye
    /// space; unlike glTexGen they are not transformed when set). GL's defaults:
    /// s = (1, 0, 0, 0), t = (0, 1, 0, 0), r = q = 0 — set q = (0, 0, 0, 1) for 2D use.
    void setGenerationPlanes(const std::array<glm::vec4, 4>& planes) { planes_ = planes; touch(); }
    const std::array<glm::vec4, 4>& getGenerationPlanes() const noexcept { return planes_; }

    /// Projective texturing (the book's eq. 3.8): every frame the unit's texture matrix
    /// becomes T = B·P·M_we·M_ow — P the projector's projection (Camera::getProjection
    /// with aspect 1, i.e. its own aspect ratio or 1 when it has none), M_we world →
    /// projector (the inverse of its world transform), M_ow the drawn mesh's object →
    /// world, B the bias [−1, 1] → [0, 1] — applied to the object-space position
    /// (x, y, z, 1): while a projector is set the unit's coordinates are POSITION's
    /// whatever setCoordinateGeneration says, and the texture's own transform is
    /// ignored. Where the interpolated q ≤ 0 (behind the projector's plane) the unit's
    /// texel is (0, 0, 0, 0) before its base format applies, so MODULATE, REPLACE and
    /// ADD give no light there. A projector with a singular world transform switches
    /// the unit off for that draw. Non-owning (like M3G references: the camera must
    /// outlive its use here); null switches projection off. Throws nothing.
    void setProjector(Camera* projector) noexcept { projector_ = projector; touch(); }
    Camera* getProjector() const noexcept { return projector_; }

    /// Dot3 bump lighting: every frame, each vertex's primary colour becomes
    /// 0.5·L + 0.5 (alpha: the colour's own) with L the unit tangent-space direction
    /// from the vertex to `light` — DIRECTIONAL (and AMBIENT): towards the light, −its
    /// direction; OMNI, SPOT: towards its position — in the frame (T, B = w·(N × T), N)
    /// of the vertex buffer's tangents (xyz, handedness w) and normals, T made
    /// orthogonal to N. Without tangents T comes from the texture coordinates of this
    /// unit's set (per-triangle ∂position/∂s, summed per vertex), else any unit vector
    /// orthogonal to N; without normals N = +Z of object space. Directions are taken in
    /// object space. Only the vertex colour is replaced: an appearance with a Material
    /// lights it as usual (use none, and a DOT3_RGB TextureCombiner). Non-owning; null:
    /// off. Throws nothing.
    void setBumpLight(Light* light) noexcept { bumpLight_ = light; touch(); }
    Light* getBumpLight() const noexcept { return bumpLight_; }

    /// The combiner, then the projector and the bump light when set (non-owning).
    std::vector<Object3D*> getReferences() const override;

protected:
    Texture() = default;

private:
    Filter minFilter_ = FILTER_LINEAR_MIPMAP_LINEAR, magFilter_ = FILTER_LINEAR;
    Wrap wrapS_ = WRAP_REPEAT, wrapT_ = WRAP_REPEAT;
    Function function_ = FUNC_MODULATE;
    glm::vec4 blendColor_{0.0f};
    Ref<TextureCombiner> combiner_;
    int coordinateSet_ = -1;
    Coordinates coordinates_ = TEXCOORD;
    std::array<glm::vec4, 4> planes_{glm::vec4(1, 0, 0, 0), glm::vec4(0, 1, 0, 0), glm::vec4(0.0f), glm::vec4(0.0f)};
    // Non-owning references to nodes (duplicate() keeps them: they lie outside the
    // texture, as alignment references leaving a duplicated subtree do).
    Camera* projector_ = nullptr;
    Light* bumpLight_ = nullptr;
};

} // namespace tessera
