// exportGltf(): writes nodes (which pull in meshes, materials, textures, cameras
// and lights), then the animations of those nodes, the root extensions, and the files.
#include "ExportState.h"

#include <new>

namespace tessera::loaders {

ExportOptions exportOptionsFor(const ImportResult& imported) {
    ExportOptions o;
    if (imported.defaultLight && imported.headlight) o.omit.push_back(imported.headlight);
    if (imported.defaultCamera && !imported.cameras.empty()) {
        const Camera* camera = imported.cameras.back();
        // The importer puts the default camera in a holder Group carrying its pose.
        o.omit.push_back(camera->getParent() && camera->getParent() != imported.world.get()
                             ? static_cast<const Node*>(camera->getParent())
                             : camera);
    }
    if (imported.ambient) o.omit.push_back(imported.ambient);
    for (const auto& a : imported.animations) o.animations.push_back({a.controller.get(), a.ticksPerSecond});
    return o;
}

namespace {

void exportOrThrow(const World& world, const std::filesystem::path& file, const ExportOptions& options) {
    using namespace gltf::exporter;
    State s(file, options);

    s.doc["asset"] = {{"version", "2.0"}, {"generator", "Tessera exportGltf"}};
    writeNodes(s, world);
    writeAnimations(s, world);
    if (!s.extensionsUsed.empty()) {
        s.doc["extensionsUsed"] = json::array();
        for (const auto& e : s.extensionsUsed) s.doc["extensionsUsed"].push_back(e);
    }
    writeFiles(s);
}

} // namespace

void exportGltf(const World& world, const std::filesystem::path& file, const ExportOptions& options) {
    try {
        exportOrThrow(world, file, options);
    } catch (const tessera::Error&) {
        throw;
    } catch (const std::bad_alloc&) {
        throw;
    } catch (const std::exception& e) {
        // A filesystem or JSON library failure: still one of our errors, naming the file.
        throw tessera::Error(ErrorCode::Io, "exportGltf(): " + file.string() + ": " + e.what());
    }
}

} // namespace tessera::loaders
