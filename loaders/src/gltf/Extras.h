// Extras: every glTF object's `extras` kept as the user object (GltfExtras, see
// GltfImporter.h) of the engine objects made from it, and the glTF names of the
// objects the build does not name itself (Material, Image2D). Private to the loaders.
#pragma once

#include "GltfContext.h"
#include "SceneObjects.h"

namespace tessera::loaders::gltf {

/// Gives `target` the user object GltfExtras{object["extras"] as JSON} when
/// `object` is a JSON object with extras; otherwise leaves it alone.
void setExtras(Object3D& target, const json& object);

/// After the build: the extras of the nodes, meshes, materials, cameras, lights,
/// images, animations and of `scene` (−1: none) onto their engine objects.
void keepExtras(const Context& ctx, const SceneObjects& objects, ImportResult& result, int scene);

} // namespace tessera::loaders::gltf
