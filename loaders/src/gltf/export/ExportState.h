// The exporter's shared state: the glTF document being built (nlohmann::json, so
// every number is written exactly as chosen), the binary buffer, and the caches
// that let objects shared in the engine (vertex arrays, images, appearances) be
// written once. Each concept has its own file; this header declares their entry
// points. Private to the loaders.
#pragma once

#include <loaders/GltfExporter.h>

#include <engine/Appearance.h>
#include <engine/Camera.h>
#include <engine/Light.h>
#include <engine/Mesh.h>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <map>
#include <set>
#include <span>
#include <string>
#include <vector>

namespace tessera::loaders::gltf::exporter {

using json = nlohmann::json;

/// A float as a JSON number: the shortest decimal that reads back as exactly `f`.
/// Throws IllegalArgument (naming `what`) for NaN and infinities, which JSON lacks.
json number(float f, const std::string& what);
json numbers(std::span<const float> values, const std::string& what);
/// The float x nearest `guess` (within a few ulps) for which f(x) == target, or
/// `guess` when none is: the exporter writes values the importer maps back exactly.
float preimage(float target, float guess, const std::function<float(float)>& f);

struct State {
    State(const std::filesystem::path& f, const ExportOptions& o);

    std::filesystem::path file;
    std::string name; ///< file.string(), for messages
    const ExportOptions& options;
    std::set<const Node*> omit;

    json doc = json::object();
    std::vector<std::uint8_t> bin;
    std::set<std::string> extensionsUsed;

    std::map<std::string, int> accessorCache; ///< identity of the source data → accessor
    std::map<std::string, int> jsonCache;     ///< "<array>:<dump>" → index (samplers, materials, meshes…)
    std::map<const Image2D*, int> images;
    std::vector<const Image2D*> imageList;    ///< in index order, written by the file writer
    std::map<const TextureCube*, int> cubeMaps;
    std::map<const Node*, int> nodeIndex;     ///< engine node → glTF node (folded leaves too)
    std::vector<const Camera*> cameraOrder;   ///< cameras in traversal order

    /// Throws tessera::Error(IllegalArgument, "exportGltf(): <file>: <what>").
    [[noreturn]] void fail(const std::string& what) const;
    /// Appends `value` to the top-level array `key` and returns its index.
    int append(const char* key, json value);
    /// Like append, but an identical value already written is reused.
    int appendUnique(const char* key, json value);
};

/// "Class 'name'" for messages.
std::string describe(const Object3D& object);

// Buffers and accessors (BufferWriter.cpp).
/// A float accessor of `components` (1–4, 16 = MAT4) per element; POSITION wants min/max.
int writeFloatAccessor(State& s, const std::vector<float>& values, int components, bool minMax,
                       int target);
/// An index accessor: UNSIGNED_SHORT when every index fits, else UNSIGNED_INT.
int writeIndexAccessor(State& s, const std::vector<std::uint32_t>& indices);
/// A bufferView over `bytes` (images in a .glb).
int writeBufferView(State& s, std::span<const std::uint8_t> bytes);

// Nodes (NodeWriter.cpp): the world's tree into nodes and scenes.
void writeNodes(State& s, const World& world);

// Animations (AnimationWriter.cpp): the tracks on the written nodes, after writeNodes.
void writeAnimations(State& s, const World& world);

// Meshes (MeshWriter.cpp): the folded Meshes of one node → a glTF mesh index.
int writeMesh(State& s, const std::vector<const Mesh*>& meshes);

// Materials, textures, samplers, images, cube maps (MaterialWriter.cpp).
/// The material for `appearance` (may be null: M3G's defaults) drawing `vertices`;
/// `flip` when the mesh's world matrix mirrors (the importer's winding flip).
/// `writeColors` receives whether the primitive's COLOR_0 is written (under baseColorFactor 1).
int writeMaterial(State& s, const Appearance* appearance, const VertexBuffer& vertices, bool flip,
                  const Mesh& owner, bool& writeColors);
int writeImage(State& s, const Image2D& image);
int writeTexture2D(State& s, const Texture2D& texture);
int writeCubeMap(State& s, const TextureCube& cube);

// Cameras and lights (CameraLightWriter.cpp).
int writeCamera(State& s, const Camera& camera);
int writeLight(State& s, const Light& light);

// The TESSERA_m3g extension (M3gExtensionWriter.cpp), GLTF-MAPPING.md §2.
json m3gMaterial(State& s, const Appearance* appearance, bool flip, const Mesh& owner);
json m3gSceneOrNull(State& s, const World& world);
json m3gNodeOrNull(const Node& node);
json m3gLightOrNull(const Light& light);
json m3gFog(State& s, const Fog& fog);

// Files (GltfFileWriter.cpp): the document, buffer and images to disk.
void writeFiles(State& s);

} // namespace tessera::loaders::gltf::exporter
