// SceneObjects: what the build phase made for each glTF index, so the parts that
// come after a node is built (skins, morph weights, animations) can find the
// engine objects standing for it. A node may stand in several places: its Group
// in the scene, and a mirror Group in each skinned mesh's skeleton (SkinBuilder),
// which an animation must move together. Private to the loaders.
#pragma once

#include <engine/Camera.h>
#include <engine/Group.h>
#include <engine/Light.h>
#include <engine/MorphingMesh.h>

#include <vector>

namespace tessera::loaders::gltf {

struct SceneObjects {
    /// node index → its Groups: the scene's first (when the node is in the chosen
    /// scene), then its mirrors in skeletons. Owned by the world.
    std::vector<std::vector<Group*>> nodes;
    /// node index → the MorphingMeshes of its mesh's primitives (MORPH_WEIGHTS targets).
    std::vector<std::vector<MorphingMesh*>> morphs;
    /// node index → whether its Group carries a glTF matrix (not animatable).
    std::vector<bool> hasMatrix;

    void resize(std::size_t nodeCount) {
        nodes.resize(nodeCount);
        morphs.resize(nodeCount);
        hasMatrix.resize(nodeCount, false);
    }
};

} // namespace tessera::loaders::gltf
