// SkinBuilder: glTF skins → SkinnedMesh (the engine's glTF joint path,
// SkinnedMesh::setJoints). glTF's joints are ordinary scene nodes, while an engine
// skeleton must be the mesh's own child; so each skinned primitive gets a mirror
// skeleton: a Group for every joint and every ancestor of one, with the glTF
// node's local transform, hung from an identity root. The skinned mesh sits at
// the World's root with an identity transform, which makes each joint's mirror →
// mesh transform the joint's world matrix and ignores the skinned node's own
// transform, as glTF asks. The mirrors are registered in SceneObjects, so an
// animation of a joint moves the scene's Group and its mirrors together (the same
// AnimationTrack on each). Vertices: v' = Σ wᵢ · Jᵢ · IBMᵢ · v over JOINTS_0 and
// WEIGHTS_0 (the engine has four influences per vertex: JOINTS_1/WEIGHTS_1 are
// reported and ignored). A joint index ≥ the joint count with a non-zero weight
// is refused; with weight 0 it is harmless and is set to joint 0.
#pragma once

#include "GltfContext.h"
#include "SceneObjects.h"

#include <engine/SkinnedMesh.h>

#include <glm/vec3.hpp>

#include <map>
#include <tuple>
#include <vector>

namespace tessera::loaders::gltf {

/// Validate phase (GltfValidate's hook): /skins (joints are distinct node indices,
/// inverseBindMatrices a MAT4 FLOAT accessor with count ≥ the joint count,
/// skeleton a node) and each node's skin (a node with a skin needs a mesh).
void validateSkins(Context& ctx);

class SkinBuilder {
public:
    SkinBuilder(Context& ctx, SceneObjects& objects) : ctx_(ctx), objects_(objects) {}

    /// Whether node `node` is drawn skinned: it has a skin and a mesh.
    bool isSkinned(int node) const;

    struct Built {
        Ref<SkinnedMesh> mesh;          ///< null: drawn unskinned (reported)
        std::vector<glm::vec3> bounds;  ///< the skinned rest-pose vertices, in world space
    };
    /// The SkinnedMesh of primitive `k` of node `node`'s mesh. `vertices` were built
    /// from the primitive's accessors of `sourceCount` elements, un-indexed through
    /// `corners` when it is not empty (vertex i is source vertex corners[i]);
    /// `positions` are its object-space positions. Throws ImportError for a bad
    /// JOINTS_0/WEIGHTS_0 (type, count, joint index out of range).
    Built build(int node, int k, const Ref<VertexBuffer>& vertices, const Ref<IndexBuffer>& indices,
                const Ref<Appearance>& appearance, std::size_t sourceCount,
                const std::vector<std::uint32_t>& corners, const std::vector<glm::vec3>& positions);

    /// The skinned meshes made so far; the scene builder adds them to the World's root.
    const std::vector<Ref<SkinnedMesh>>& meshes() const noexcept { return meshes_; }

private:
    struct JointArrays {
        Ref<VertexArray> indices, weights;
    };
    JointArrays jointArrays(int mesh, int k, int skin, std::size_t sourceCount,
                            const std::vector<std::uint32_t>& corners);
    Ref<Group> mirror(int skin, std::vector<Ref<Node>>& joints);
    const std::vector<glm::mat4>& inverseBind(int skin);

    Context& ctx_;
    SceneObjects& objects_;
    std::vector<int> parents_; ///< node → parent node (-1: a root), made on first use
    std::map<std::tuple<int, int, int>, JointArrays> arrays_; ///< (mesh, primitive, skin)
    std::map<int, std::vector<glm::mat4>> inverseBind_;
    std::vector<Ref<SkinnedMesh>> meshes_;
};

} // namespace tessera::loaders::gltf
