// EXT_mesh_gpu_instancing: a node's mesh drawn once per instance, each with its
// own TRS from the extension's TRANSLATION / ROTATION / SCALE accessors. The
// engine has no instanced draw, so SceneBuilder makes one Group per instance
// (carrying that TRS, under the node's Group) holding one Mesh per primitive;
// the Meshes share the primitive's VertexBuffer, IndexBuffer and Appearance.
// Private to the loaders.
#pragma once

#include "GltfContext.h"

#include <engine/Group.h>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include <optional>
#include <vector>

namespace tessera::loaders::gltf {

struct Instance {
    glm::vec3 translation{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
    glm::vec3 scale{1.0f};
};

/// The instances of node `node`, or nullopt when it has no EXT_mesh_gpu_instancing
/// (or no mesh: then it warns). `budget` is what is left of ImportOptions::maxInstances
/// for the whole import; it is reduced by the count. Throws ImportError: Malformed
/// for bad accessors (naming /nodes/n/extensions/EXT_mesh_gpu_instancing/...),
/// LimitExceeded above the budget.
std::optional<std::vector<Instance>> readInstances(Context& ctx, int node, std::int64_t& budget);

/// A Group carrying the instance's TRS, named "<node name> instance <i>".
Ref<Group> instanceGroup(const Instance& instance, const std::string& nodeName, std::size_t i);

} // namespace tessera::loaders::gltf
