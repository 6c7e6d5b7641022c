// AnimationPointer: KHR_animation_pointer channels (target.path "pointer", the
// JSON pointer in target.extensions.KHR_animation_pointer.pointer) onto the
// AnimationTrack properties M3G can animate, on the engine objects SceneObjects
// recorded for the pointed-at glTF object:
//
//   /nodes/N/translation | rotation | scale     TRANSLATION | ORIENTATION | SCALE (the node's Groups)
//   /nodes/N/weights                            MORPH_WEIGHTS (the node's MorphingMeshes)
//   /nodes/N/extensions/KHR_node_visibility/visible   VISIBILITY (bool: STEP, UNSIGNED_BYTE, ≠ 0 is true)
//   /materials/M/pbrMetallicRoughness/baseColorFactor  on every Material made from M, as the
//       default mapping derives them (GLTF-MAPPING.md §1): DIFFUSE_COLOR = rgb, ALPHA = a,
//       AMBIENT_COLOR = rgb, SPECULAR_COLOR = mix(0.04, rgb, metallic)·(1 − roughness) with M's
//       (unanimated) metallic and roughness factors
//   /materials/M/emissiveFactor                 EMISSIVE_COLOR × M's emissiveStrength
//   /extensions/KHR_lights_punctual/lights/L/color | intensity   COLOR | INTENSITY (L's Lights)
//   /extensions/KHR_lights_punctual/lights/L/spot/outerConeAngle SPOT_ANGLE, radians → degrees
//   /cameras/C/perspective/yfov                 FIELD_OF_VIEW, radians → degrees (C's Cameras)
//   /cameras/C/perspective/znear | zfar         NEAR_DISTANCE | FAR_DISTANCE
//
// Every mapping is affine per component (value·scale + offset), so it is applied to
// the keyframe values (and the scale alone to CUBICSPLINE tangents) and the
// engine's interpolation of the mapped keys equals the mapping of glTF's
// interpolated value. Any other well-formed pointer is reported once, as a warning
// naming it, and ignored; a malformed pointer, an index out of range, a property
// the asset does not define (spot of a non-spot light, perspective of an
// orthographic camera, an absent zfar, weights of a node without morph targets) or
// an output accessor of the wrong type is an ImportError with its JSON path.
// Private to the loaders.
#pragma once

#include "GltfContext.h"
#include "SceneObjects.h"

#include <glm/vec4.hpp>

#include <string>
#include <utility>
#include <vector>

namespace tessera::loaders::gltf {

/// How keyframe components become track components: track component c is
/// offset[c] + scale[c] · output component (first + c), for `count` components
/// (0: all of the output's, or the morph targets' for MORPH_WEIGHTS); `boolean`
/// maps 0 → 0 and anything else → 1 instead.
struct ValueMap {
    int first = 0;
    int count = 0;
    glm::vec4 scale{1.0f};
    glm::vec4 offset{0.0f};
    bool boolean = false;
};

/// One track to make for a pointer channel: `property` over `targets`.
struct PointerBinding {
    int property = 0;
    std::vector<Object3D*> targets;
    ValueMap map;
    int node = -1; ///< for MORPH_WEIGHTS: the node whose mesh gives the target count
};

/// What a pointer channel animates: the key that must not repeat within one
/// animation ((node, "translation") as for plain channels, else (−1, pointer)) and
/// its bindings. Empty bindings: nothing in the imported scene to animate (or a
/// pointer not supported, already warned about).
struct PointerChannel {
    std::pair<int, std::string> key;
    std::vector<PointerBinding> bindings;
};

/// Validate phase (validateAnimations' hook for a "pointer" channel): the
/// extension object and its pointer's syntax, the pointed-at object and property,
/// no target.node, and the output accessor of `sampler` (type, component type,
/// count: the input's × 3 for CUBICSPLINE × the morph targets for weights; STEP for
/// a bool). `channelPath` is /animations/a/channels/c; `samplerPath` its sampler's.
void validatePointerChannel(Context& ctx, const json& channel, const std::string& channelPath,
                            const json& sampler, const std::string& samplerPath);

/// Build phase: the bindings of pointer channel `channelPath` (validated), with
/// warnings for a pointer the loader does not animate and for base colours that
/// COLOR_0 (vertex colour tracking) or KHR_materials_unlit keep from showing.
PointerChannel pointerChannel(Context& ctx, const SceneObjects& objects, const json& channel,
                              const std::string& channelPath);

} // namespace tessera::loaders::gltf
