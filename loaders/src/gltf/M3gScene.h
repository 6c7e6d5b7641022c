// The scene, node and light parts of TESSERA_m3g (GLTF-MAPPING.md §2, §3.2,
// §3.3, §3.7, §3.9, §3.10, §3.14, §3.16), applied by SceneBuilder on the objects
// the default mapping made.
#pragma once

#include "GltfContext.h"

#include <engine/Camera.h>
#include <engine/Group.h>
#include <engine/Light.h>
#include <engine/World.h>

#include <map>

namespace tessera::loaders::gltf::m3g {

/// §3.2: false when some light of the file has mode AMBIENT (then the implicit
/// (0.2, 0.2, 0.2) ambient is dropped).
bool wantsImplicitAmbient(const Context& ctx);

/// Whether KHR_lights_punctual light `light` is made an AMBIENT light (it then
/// takes none of GL's eight light slots).
bool isAmbientLight(const Context& ctx, int light);

/// Mode, attenuation, spot exponent and scope of light `light` onto `target`.
void applyLight(const Context& ctx, int light, Light& target);

/// Node `node`'s alpha factor, rendering and picking enables onto `group` (the
/// Group made for the node: M3G inherits these down the tree), and its scope,
/// which is per node (§3.10): ANDed into the scope of `group` and of each of its
/// children present now — the node's own meshes, camera and light, made before
/// its child nodes — so that a light's own scope is ANDed with its node's.
void applyNode(const Context& ctx, int node, Group& group);

/// The engine objects made for each glTF node of the imported scene.
struct NodeObjects {
    std::map<int, Group*> groups;
    std::map<int, Camera*> cameras;
    std::map<int, Light*> lights;
};

/// Scene `scene`'s active camera, background and fog onto `world`.
void applyScene(Context& ctx, int scene, World& world, const NodeObjects& nodes);

/// Binds what textures refer to by node index (§3.3) once the tree is built:
/// projector cameras, bump-map lights and the viewpoints of rendered cube maps.
/// Throws ImportError (with the reference's JSON path) for a node outside the
/// imported scene, or whose light was not imported.
void bindNodeReferences(Context& ctx, const NodeObjects& nodes);

} // namespace tessera::loaders::gltf::m3g
