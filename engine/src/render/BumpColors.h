// BumpColors: the per-vertex primary colours of dot3 bump lighting
// (Texture::setBumpLight; GLTF-MAPPING.md §2 `bumpLight`): 0.5·L + 0.5 with L the
// unit tangent-space direction from each vertex to the light, so that a DOT3_RGB
// combiner computes N·L with the normal map's texel. Computed on the CPU per
// (vertex streams, index buffer, unit) and cached: recomputed only when the
// streams' content (VertexStreams::version: the vertex buffer and its arrays, or
// the deformation), the index buffer's revision, the coordinate set, or the light
// in object space (its mode, position or direction through the light's and the
// mesh's transforms, compared by value) changed — so an unchanged frame does no
// work. Called by Graphics3D's prepare() only for units with a bump light.
#pragma once

#include "render/GeometryCache.h"

#include <engine/IndexBuffer.h>
#include <engine/Light.h>

#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>
#include <memory>
#include <unordered_map>
#include <vector>

namespace tessera::render {

/// The light as bump lighting sees it in object space: (direction towards the
/// light, 0) for DIRECTIONAL and AMBIENT, (position, 1) for OMNI and SPOT.
glm::vec4 bumpLightInObjectSpace(const Light& light, const glm::mat4& worldToObject);

/// The colours (4 per vertex, RGBA) for the vertices of `streams`: RGB = 0.5·L + 0.5,
/// A = the vertex's own alpha (its colour's, else `defaultAlpha`). The tangent frame
/// is (T, w·(N × T), N): N the normal (+Z without normals), T the tangent made
/// orthogonal to N; without tangents T and w come from the triangles of `triangles`
/// and the texture coordinates of set `coordSet` (∂p/∂s summed per vertex, w the
/// sign that makes B follow ∂p/∂t), else any unit vector orthogonal to N (w = 1).
std::vector<float> computeBumpColors(const VertexStreams& streams, const IndexBuffer& triangles, int coordSet,
                                     const glm::vec4& lightInObject, float defaultAlpha);

class BumpColors {
public:
    /// The cached colours of computeBumpColors (see the header comment for when they
    /// are recomputed). Valid until the next call or frame.
    const std::vector<float>& colors(const VertexStreams& streams, const IndexBuffer& triangles, int coordSet,
                                     const glm::vec4& lightInObject, float defaultAlpha);
    /// Starts a render call: drops the entries the previous call did not use.
    void beginFrame();
    /// How many times colours were computed (RenderStats::bumpColorsComputed).
    std::uint64_t computations() const noexcept { return computations_; }

private:
    struct Key {
        const VertexStreams* streams;
        const IndexBuffer* triangles;
        int coordSet;
        bool operator==(const Key&) const = default;
    };
    struct KeyHash {
        std::size_t operator()(const Key& k) const noexcept;
    };
    struct Entry {
        bool computed = false;
        std::uint64_t version = 0;
        std::weak_ptr<const Object3D> triangles;
        unsigned trianglesRevision = 0;
        glm::vec4 light{0.0f};
        float defaultAlpha = 1.0f;
        std::uint64_t lastFrame = 0;
        std::vector<float> colors;
    };
    std::unordered_map<Key, Entry, KeyHash> entries_;
    std::uint64_t frame_ = 0, computations_ = 0;
};

} // namespace tessera::render
