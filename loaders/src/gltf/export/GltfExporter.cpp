// exportGltf(): checks the world for what cannot be written (animation tracks
// anywhere in it), then writes nodes (which pull in meshes, materials, textures,
// cameras and lights), the root extensions, and the files.
#include "ExportState.h"

#include <engine/AnimationTrack.h>

#include <functional>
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
    return o;
}

namespace {

void exportOrThrow(const World& world, const std::filesystem::path& file, const ExportOptions& options) {
    using namespace gltf::exporter;
    State s(file, options);

    // Animations are not written yet: refuse rather than drop them silently.
    std::set<const Object3D*> seen;
    std::function<void(const Object3D&)> check = [&](const Object3D& o) {
        if (!seen.insert(&o).second) return;
        if (auto* n = dynamic_cast<const Node*>(&o); n && s.omit.count(n)) return;
        if (o.getAnimationTrackCount() > 0)
            s.fail(describe(o) + " has animation tracks, which the exporter does not write yet");
        for (const Object3D* r : o.getReferences())
            if (r) check(*r);
    };
    check(world);

    s.doc["asset"] = {{"version", "2.0"}, {"generator", "Tessera exportGltf"}};
    writeNodes(s, world);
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
