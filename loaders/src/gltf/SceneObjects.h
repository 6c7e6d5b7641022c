// SceneObjects: what the build phase made for each glTF index, so the parts that
// come after a node is built (skins, morph weights, animations) can find the
// engine objects standing for it. A node may stand in several places: its Group
// in the scene, and a mirror Group in each skinned mesh's skeleton (SkinBuilder),
// which an animation must move together. Cameras, lights, materials and meshes
// are recorded per glTF index for KHR_animation_pointer and for extras.
// Private to the loaders.
#pragma once

#include <engine/Appearance.h>
#include <engine/Camera.h>
#include <engine/Group.h>
#include <engine/Light.h>
#include <engine/Mesh.h>
#include <engine/MorphingMesh.h>

#include <algorithm>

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

    /// glTF index → the engine objects made from it (each once), for the cameras
    /// (one Camera per node instancing it), KHR_lights_punctual lights, meshes (one
    /// Mesh per primitive and node), materials (one Appearance, and one Material
    /// unless unlit, per variant MaterialMapper made).
    std::vector<std::vector<Camera*>> cameras;
    std::vector<std::vector<Light*>> lights;
    std::vector<std::vector<Mesh*>> meshes;
    std::vector<std::vector<Appearance*>> appearances;
    std::vector<std::vector<Material*>> materials;

    /// Records `object` under glTF index `index` (ignored when < 0 or already there).
    template <class T> static void record(std::vector<std::vector<T*>>& table, int index, T* object) {
        if (index < 0 || !object) return;
        if (table.size() <= std::size_t(index)) table.resize(std::size_t(index) + 1);
        auto& list = table[std::size_t(index)];
        if (std::find(list.begin(), list.end(), object) == list.end()) list.push_back(object);
    }
    /// The objects recorded under `index` (none when out of range).
    template <class T> static const std::vector<T*>& at(const std::vector<std::vector<T*>>& table, std::size_t index) {
        static const std::vector<T*> none;
        return index < table.size() ? table[index] : none;
    }
    void recordAppearance(int material, Appearance* app) {
        record(appearances, material, app);
        if (app) record(materials, material, app->getMaterial().get());
    }

    void resize(std::size_t nodeCount) {
        nodes.resize(nodeCount);
        morphs.resize(nodeCount);
        hasMatrix.resize(nodeCount, false);
    }
};

} // namespace tessera::loaders::gltf
