// The glTF 2.0 exporter: a tessera::World → a .gltf file with one .bin buffer and
// PNG images next to it, or one self-contained .glb (chosen by the file's
// extension). What plain glTF can say is written the way GLTF-MAPPING.md §1 reads
// it back (so another renderer sees something sensible and importGltf() rebuilds
// the same scene); what it cannot say goes into the TESSERA_m3g extension of §2
// (listed in extensionsUsed, not required).
//
//     auto scene = tessera::loaders::importGltf("in.gltf");
//     tessera::loaders::exportGltf(*scene.world, "out.gltf",
//                                  tessera::loaders::exportOptionsFor(scene));
//
// Node mapping: a Group becomes a node with its TRS (the composite matrix when a
// generic matrix M is set); the Mesh, Camera and Light children at the start of a
// Group's children (Meshes first, then one Camera, then one Light — the order the
// importer makes them) that have an identity transform, default node state and
// no animation tracks are folded into that node, so import → export → import keeps the structure.
// Other Meshes, Cameras and Lights become nodes of their own. A MorphingMesh is
// a mesh with morph targets (POSITION and NORMAL displacements) and its weights;
// it folds only with MorphingMeshes of as many targets and the same weights.
//
// Animations: each AnimationController driving the written nodes' translation,
// orientation or scale, or MorphingMeshes' weights, becomes one glTF animation (its name the controller's),
// keyframe for keyframe (STEP, LINEAR, SLERP as rotation LINEAR, CUBICSPLINE with
// its tangents). Its keyframe ticks become seconds by ExportOptions::animations,
// else through the controller's speed and reference point, world time in
// milliseconds (M3G's animate(int)). The weight is not written (a glTF animation
// plays at full weight).
//
// Refused with tessera::Error (IllegalArgument, naming the object): Sprite3D,
// SkinnedMesh, morph targets that move colours or texture coordinates, GENERIC cameras, 3- or 4-component texture
// coordinates, 4-component positions, non-finite numbers; and the animations glTF
// cannot play as M3G does: tracks on other properties or objects than a node's
// translation, orientation and scale and a MorphingMesh's weights, on the World or on a node with a generic
// matrix, SPLINE and SQUAD, LINEAR orientation (a normalised lerp, not glTF's
// slerp), SLERP keys more than 180° apart, LOOP, an active interval, speed ≤ 0,
// keys before world time 0, two tracks of one controller on one property.
// I/O failures are tessera::Error with code Io naming the file.
#pragma once

#include <loaders/GltfImporter.h>

#include <engine/World.h>

#include <filesystem>
#include <vector>

namespace tessera::loaders {

struct ExportOptions {
    /// Nodes (with everything below them) not to write: e.g. what the importer
    /// added by itself (default camera, headlight, implicit ambient), which would
    /// otherwise be written as content and change what a re-import adds.
    std::vector<const Node*> omit;

    /// Controllers whose keyframe ticks are seconds × ticksPerSecond, written first
    /// as glTF animations in this order: what importGltf() made (exportOptionsFor()
    /// lists ImportResult::animations), so that after export and import again,
    /// apply(i, t) poses what it posed before, whatever apply() did to the
    /// controllers' reference points meanwhile. Controllers not listed follow in the
    /// order the world reaches them. A controller without tracks on written nodes
    /// is not written (glTF animations need a channel), which shifts the indices after it.
    struct Timeline {
        const AnimationController* controller = nullptr;
        float ticksPerSecond = 1.0e6f;
    };
    std::vector<Timeline> animations;
};

/// The options that leave out what importGltf() added on its own (the default
/// camera's holder, the headlight, the implicit ambient light) and keep its
/// animations' timelines, so that exporting an imported world and importing it
/// again gives the same world and the same animations.
ExportOptions exportOptionsFor(const ImportResult& imported);

/// Writes `world` to `file` (.glb: one binary file; anything else: .gltf JSON
/// plus `<stem>.bin` and `<stem>_<n>.png` in the same folder, overwritten).
/// Expects the world's active camera, when set, to be in its tree and not omitted
/// (else it is just not named). Throws tessera::Error: IllegalArgument for content
/// glTF + TESSERA_m3g cannot hold (the message names the object), Io when a file
/// cannot be written.
void exportGltf(const World& world, const std::filesystem::path& file, const ExportOptions& options = {});

} // namespace tessera::loaders
