// Helpers shared by the loader tests: paths to the corpus, test data and output, a
// depth-first walk of an imported World collecting meshes, cameras and lights, and
// the two import checks the feature tests make.
#pragma once

#include <loaders/GltfImporter.h>

#include <engine/Group.h>
#include <engine/Light.h>
#include <engine/Mesh.h>

#include <catch2/catch.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace loaders_test {

inline std::filesystem::path corpus() { return TESSERA_GLTF_CORPUS_DIR; }
inline std::filesystem::path data(const std::string& name) {
    return std::filesystem::path(TESSERA_LOADERS_TEST_DATA) / name;
}
/// tests/loaders/output/<folder>/<name> (the folder made if need be): where a test
/// writes what it exports.
inline std::filesystem::path outputFile(const std::string& folder, const std::string& name) {
    const auto dir = std::filesystem::path(TESSERA_LOADERS_TEST_OUTPUT) / folder;
    std::filesystem::create_directories(dir);
    return dir / name;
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

/// Imports `file` expecting an ImportError at exactly `jsonPath` saying exactly
/// `problem` (and of `kind`, when given).
inline void requireImportError(const std::filesystem::path& file, const std::string& jsonPath,
                               const std::string& problem,
                               std::optional<tessera::loaders::ImportError::Kind> kind = std::nullopt) {
    try {
        tessera::loaders::importGltf(file);
        FAIL("no ImportError");
    } catch (const tessera::loaders::ImportError& e) {
        if (kind) CHECK(e.kind() == *kind);
        CHECK(e.jsonPath() == jsonPath);
        CHECK(e.problem() == problem);
    }
}

/// Imports the sample model `relative` (nullopt when the corpus is absent) and checks
/// that no warning says a feature is "not supported".
inline std::optional<tessera::loaders::ImportResult> importSampleFully(const std::string& relative) {
    const auto path = sample(relative);
    if (path.empty()) return std::nullopt;
    auto scene = tessera::loaders::importGltf(path);
    for (const auto& w : scene.diagnostics.warnings) CHECK(w.message.find("not supported") == std::string::npos);
    return scene;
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
