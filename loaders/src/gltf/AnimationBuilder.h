// AnimationBuilder: glTF animations → one AnimationController each, with an
// AnimationTrack per channel and target object (the scene's Group of the node and
// its skeleton mirrors, or the node's MorphingMeshes), GLTF-MAPPING.md §1:
//   translation → TRANSLATION, rotation → ORIENTATION, scale → SCALE,
//   weights → MORPH_WEIGHTS;
//   STEP → STEP; LINEAR → LINEAR (rotation: SLERP, with each key flipped into the
//   previous one's hemisphere so the engine's no-flip slerp takes glTF's shortest
//   arc); CUBICSPLINE → KeyframeSequence::CUBICSPLINE, its tangents divided by the
//   ticks per second (glTF's are per second).
// Times: glTF seconds → ticks of 1 µs (ImportResult::Animation::ticksPerSecond),
// rounded; keyframe sequences are CONSTANT, like glTF's clamping.
#pragma once

#include "GltfContext.h"
#include "SceneObjects.h"

#include <vector>

namespace tessera::loaders::gltf {

/// Validate phase (GltfValidate's hook): /animations — channels and samplers,
/// their indices, interpolation names, the input (SCALAR FLOAT) and output
/// accessors' types and counts (input count, × 3 for CUBICSPLINE, × the morph
/// target count for weights). The input's values are checked when building.
void validateAnimations(Context& ctx);

/// Build phase: the file's animations over the objects the scene builder made.
/// Throws ImportError when a sampler's times are negative, not finite or not
/// strictly increasing.
std::vector<ImportResult::Animation> buildAnimations(Context& ctx, const SceneObjects& objects);

} // namespace tessera::loaders::gltf
