// MorphBuilder: glTF morph targets → MorphingMesh (R = B + Σ wᵢ·(Tᵢ − B)). A glTF
// target holds displacements; the engine's targets hold values, so target i is
// the base plus its POSITION and NORMAL displacements (TANGENT is not used by the
// fixed-function pipeline and is ignored), sharing the base's colours and texture
// coordinates (no change there). Sparse targets come through AccessorReader. The
// base's positions and normals are copied as floats so that the engine's raw-value
// blend is in the same units as the targets, whatever the base's component type.
// Without NORMAL the base has flat normals; the targets keep them (they are not
// recomputed from the morphed positions). Weights: node.weights, else mesh.weights,
// else 0. The base and the targets are shared by every node using the mesh; each
// node gets its own MorphingMesh (its own weights).
#pragma once

#include "GltfContext.h"
#include "SceneObjects.h"

#include <engine/MorphingMesh.h>

#include <map>
#include <vector>

namespace tessera::loaders::gltf {

/// Validate phase (GltfValidate's hook): each primitive's targets (objects of
/// accessor indices), every primitive of a mesh with the same target count, and
/// mesh.weights and node.weights (numbers, one per target).
void validateMorphTargets(Context& ctx);

/// Number of morph targets of mesh `mesh` (its first primitive's; validated equal).
std::size_t morphTargetCount(const Context& ctx, int mesh);

class MorphBuilder {
public:
    MorphBuilder(Context& ctx, SceneObjects& objects) : ctx_(ctx), objects_(objects) {}

    /// Whether primitive `k` of mesh `mesh` has morph targets.
    bool hasTargets(int mesh, int k) const;

    /// The MorphingMesh of primitive `k` of node `node`'s mesh over `base` (built from
    /// accessors of `sourceCount` elements, un-indexed through `corners` when it is
    /// not empty). Throws ImportError for a target accessor of the wrong type or count.
    Ref<MorphingMesh> build(int node, int k, const Ref<VertexBuffer>& base, const Ref<IndexBuffer>& indices,
                            const Ref<Appearance>& appearance, std::size_t sourceCount,
                            const std::vector<std::uint32_t>& corners);

private:
    struct Shared {
        Ref<VertexBuffer> base;
        std::vector<Ref<VertexBuffer>> targets;
    };
    Shared& shared(int mesh, int k, const Ref<VertexBuffer>& base, std::size_t sourceCount,
                   const std::vector<std::uint32_t>& corners);

    Context& ctx_;
    SceneObjects& objects_;
    std::map<std::pair<int, int>, Shared> shared_;
};

} // namespace tessera::loaders::gltf
