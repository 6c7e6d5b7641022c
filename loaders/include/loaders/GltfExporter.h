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
// importer makes them) that have an identity transform and default node state
// are folded into that node, so import → export → import keeps the structure.
// Other Meshes, Cameras and Lights become nodes of their own.
//
// Refused with tessera::Error (IllegalArgument, naming the object): Sprite3D,
// SkinnedMesh, MorphingMesh, animation tracks, GENERIC cameras, 3- or 4-component
// texture coordinates, 4-component positions, non-finite numbers. I/O failures
// are tessera::Error with code Io naming the file.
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
};

/// The options that leave out what importGltf() added on its own (the default
/// camera's holder, the headlight, the implicit ambient light), so that
/// exporting an imported world and importing it again gives the same world.
ExportOptions exportOptionsFor(const ImportResult& imported);

/// Writes `world` to `file` (.glb: one binary file; anything else: .gltf JSON
/// plus `<stem>.bin` and `<stem>_<n>.png` in the same folder, overwritten).
/// Expects the world's active camera, when set, to be in its tree and not omitted
/// (else it is just not named). Throws tessera::Error: IllegalArgument for content
/// glTF + TESSERA_m3g cannot hold (the message names the object), Io when a file
/// cannot be written.
void exportGltf(const World& world, const std::filesystem::path& file, const ExportOptions& options = {});

} // namespace tessera::loaders
