// The glTF 2.0 importer: .gltf and .glb files → a tessera::World, following
// the project's glTF mapping (docs/gltf.md) exactly. Parsing is tinygltf's; images
// are decoded by OpenImageIO; every buffer, image and accessor is checked against
// the data before anything is allocated; external files are read only from the
// asset's own folder unless ImportOptions says otherwise.
//
//     auto scene = tessera::loaders::importGltf("scene.gltf");
//     g3d.render(*scene.world);
//
// On failure it throws ImportError, whose message names the file, the JSON path
// and the problem; it never crashes on bad input.
#pragma once

#include <loaders/Diagnostics.h>
#include <loaders/ImageIO.h>
#include <loaders/ImportError.h>

#include <engine/AnimationController.h>
#include <engine/Camera.h>
#include <engine/Light.h>
#include <engine/World.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <span>
#include <vector>

namespace tessera::loaders {

/// A glTF object's `extras` (any JSON value), kept as the user object
/// (Object3D::getUserObject()) of the engine object made from it: node → its
/// Groups, mesh → its Meshes, material → its Appearances and Materials, camera,
/// KHR_lights_punctual light, texture → Texture2D, image → Image2D, skin → its
/// skeleton's root Group, animation → its AnimationController, scene → the World.
/// Read it with std::any_cast<GltfExtras>(&object.getUserObject()).
struct GltfExtras {
    std::string json; ///< the value as compact JSON text (nlohmann's dump())
};

/// The values every animated property had when the file was imported (private to
/// the importer; ImportResult::apply() restores them).
struct StoredPose;

struct ImportOptions {
    /// glTF scene to import; -1 = the file's `scene`, else scene 0.
    int scene = -1;
    /// Aspect ratio (width / height) of the viewport the scene will be rendered to:
    /// the default camera of GLTF-MAPPING.md depends on it.
    float viewportAspect = 1.0f;
    /// Allow URIs that leave the asset's folder (absolute paths, "..").
    bool allowOutsideAssetFolder = false;
    ImageLimits imageLimits{};
    std::int64_t maxFileBytes = 1LL << 30;     ///< any one file (glTF, buffer, image)
    std::int64_t maxTotalBytes = 4LL << 30;    ///< all buffers and images together
    std::int64_t maxVertices = 1LL << 24;      ///< per accessor
    int maxNodeDepth = 1024;                   ///< deeper hierarchies are refused
    std::int64_t maxInstances = 1LL << 16;     ///< EXT_mesh_gpu_instancing instances, all nodes together
};

struct ImportResult {
    Ref<World> world;
    /// Camera nodes in traversal order (GLTF-MAPPING.md §1); includes the default
    /// camera when the file has none. world->getActiveCamera() is one of them.
    std::vector<Camera*> cameras;
    bool defaultCamera = false;  ///< the camera was made from the scene's bounds
    bool defaultLight = false;   ///< the headlight was added
    /// The headlight (when defaultLight): a sibling of the active camera with an
    /// identity transform. To follow another camera, move it to that camera's parent.
    Light* headlight = nullptr;
    /// The implicit global ambient light (GLTF-MAPPING.md §1), a child of the world;
    /// null when none was added.
    Light* ambient = nullptr;

    /// One glTF animation: an AnimationController driving the tracks of all its
    /// channels. Its keyframe times are in ticks of 1/ticksPerSecond s (1 µs, coarser
    /// only for animations longer than about 2000 s) and its speed is
    /// ticksPerSecond / 1000, so world time is in milliseconds as M3G's animate(int).
    /// Imported with weight 0: nothing moves until apply() (or you) says so, and a
    /// still render shows the stored pose (GLTF-MAPPING.md §3.12).
    struct Animation {
        std::string name;
        Ref<AnimationController> controller;
        float duration = 0.0f;          ///< seconds: the latest keyframe time of its samplers
        float ticksPerSecond = 1.0e6f;  ///< sequence time units per second
    };
    std::vector<Animation> animations;  ///< in the file's order

    /// Poses the world at `seconds` into animation `index` (clamped to its keyframes,
    /// as glTF does before the first and after the last): that controller gets weight
    /// 1 and the position seconds · ticksPerSecond at world time 0, every other
    /// controller weight 0, then world->animate(0). It is pure: first every property
    /// any animation of the file animates gets back its imported value, so the pose
    /// does not depend on what was applied (or changed by hand) before; properties
    /// no animation touches are left as they are. To play it yourself instead: setWeight(1),
    /// setPosition(0, startMs), then world->animate(nowMs) each frame.
    /// Expects index < animations.size() (tessera::Error IndexOutOfBounds) and finite
    /// seconds (IllegalArgument).
    void apply(std::size_t index, float seconds);

    Diagnostics diagnostics;

    /// The imported values of the animated properties, which apply() restores.
    std::shared_ptr<const StoredPose> storedPose;
};

/// Imports the .gltf or .glb at `file` (the GLB magic decides, not the extension).
/// Throws ImportError (file, JSON path, problem) on any bad input or limit exceeded.
ImportResult importGltf(const std::filesystem::path& file, const ImportOptions& options = {});

/// Imports a .gltf's JSON or a whole .glb held in memory (`bytes` is copied; the
/// limits apply to it as to a file). `nameAndFolder` stands for the file: it names
/// the asset in messages and its folder is where relative URIs are resolved and
/// confined; it need not exist. Throws ImportError as the file overload does.
ImportResult importGltf(std::span<const std::byte> bytes, const std::filesystem::path& nameAndFolder,
                        const ImportOptions& options = {});

} // namespace tessera::loaders
