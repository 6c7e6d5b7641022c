// Helpers shared by the loader tests: paths to the corpus and test data, and a
// depth-first walk of an imported World collecting meshes, cameras and lights.
#pragma once

#include <loaders/GltfImporter.h>

#include <engine/Group.h>
#include <engine/Light.h>
#include <engine/Mesh.h>

#include <catch2/catch.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace loaders_test {

inline std::filesystem::path corpus() { return TESSERA_GLTF_CORPUS_DIR; }
inline std::filesystem::path data(const std::string& name) {
    return std::filesystem::path(TESSERA_LOADERS_TEST_DATA) / name;
}
/// A Khronos sample model, or an empty path (and a warning) when the corpus is absent.
inline std::filesystem::path sample(const std::string& relative) {
    const auto p = corpus() / "khronos-sample-assets" / relative;
    if (!std::filesystem::exists(p)) {
        WARN("SKIPPED: corpus file not found: " << p.string());
        return {};
    }
    return p;
}

struct Collected {
    std::vector<tessera::Mesh*> meshes;
    std::vector<tessera::Camera*> cameras;
    std::vector<tessera::Light*> lights;
};

inline void collect(tessera::Node& node, Collected& out) {
    if (auto* m = dynamic_cast<tessera::Mesh*>(&node)) out.meshes.push_back(m);
    if (auto* c = dynamic_cast<tessera::Camera*>(&node)) out.cameras.push_back(c);
    if (auto* l = dynamic_cast<tessera::Light*>(&node)) out.lights.push_back(l);
    if (auto* g = dynamic_cast<tessera::Group*>(&node))
        for (const auto& child : g->children()) collect(*child, out);
}
inline Collected collect(tessera::World& world) {
    Collected out;
    collect(world, out);
    return out;
}

} // namespace loaders_test
