// KHR_draco_mesh_compression: the corpus's glTF-Draco variants import to the
// same geometry as their plain variants (up to draco's position quantisation)
// and render like them; broken payloads and accessors that do not describe the
// decoded data are refused with the JSON path of what is wrong.
#include "LoaderTestUtil.h"
#include "RenderCompare.h"

#include <loaders/ImportError.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <functional>
#include <tuple>

using namespace loaders_test;
using tessera::loaders::ImportError;
using tessera::loaders::importGltf;
namespace fs = std::filesystem;

namespace {

std::vector<glm::vec3> positionsOf(const tessera::Mesh& m) {
    const auto& vb = *m.getVertexBuffer();
    const auto& p = *vb.getPositions();
    std::vector<glm::vec3> out;
    for (int v = 0; v < p.getVertexCount(); ++v)
        out.push_back(vb.getPositionScale() * glm::vec3(p.getFloat(v, 0), p.getFloat(v, 1), p.getFloat(v, 2)) +
                      vb.getPositionBias());
    return out;
}

/// Each corner of each triangle of `a` as a position, sorted per triangle and
/// then overall, so that two meshes listing the same triangles in different
/// vertex orders compare equal.
std::vector<std::array<float, 9>> triangleSoup(const tessera::Mesh& m) {
    const auto pos = positionsOf(m);
    const auto& idx = m.getIndexBuffer(0)->indices();
    std::vector<std::array<float, 9>> out;
    for (std::size_t t = 0; t + 2 < idx.size(); t += 3) {
        std::array<glm::vec3, 3> c{pos[idx[t]], pos[idx[t + 1]], pos[idx[t + 2]]};
        // Rotate (keeping the winding) so the smallest corner comes first.
        auto less = [](const glm::vec3& x, const glm::vec3& y) {
            return std::tie(x.x, x.y, x.z) < std::tie(y.x, y.y, y.z);
        };
        while (less(c[1], c[0]) || less(c[2], c[0])) std::rotate(c.begin(), c.begin() + 1, c.end());
        // Quantised coordinates round to 1e-3 (the Box is 1 unit wide; draco's
        // 11+ bits per axis keep every coordinate within 5e-4).
        std::array<float, 9> key{};
        for (int k = 0; k < 3; ++k)
            for (int a = 0; a < 3; ++a) key[std::size_t(3 * k + a)] = std::round(c[std::size_t(k)][a] * 1000.0f);
        out.push_back(key);
    }
    std::sort(out.begin(), out.end());
    return out;
}

/// A copy of the Box's Draco variant in the test output folder with its JSON
/// edited by `edit`.
fs::path editedBox(const std::string& name, const std::function<void(nlohmann::json&)>& edit) {
    const fs::path src = sample("Box/glTF-Draco/Box.gltf");
    const fs::path dir = fs::path(TESSERA_LOADERS_TEST_OUTPUT) / ("draco-" + name);
    fs::create_directories(dir);
    fs::copy_file(src.parent_path() / "Box.bin", dir / "Box.bin", fs::copy_options::overwrite_existing);
    std::ifstream in(src);
    nlohmann::json j = nlohmann::json::parse(in);
    edit(j);
    std::ofstream(dir / "Box.gltf") << j.dump(1);
    return dir / "Box.gltf";
}

ImportError errorOf(const fs::path& file) {
    try {
        importGltf(file);
    } catch (const ImportError& e) {
        return e;
    }
    FAIL("no ImportError for " << file);
    throw;
}

} // namespace

TEST_CASE("GltfDraco: Box decodes to the plain Box's triangles", "[loaders][gltf][draco]") {
    const fs::path draco = sample("Box/glTF-Draco/Box.gltf"), plain = sample("Box/glTF/Box.gltf");
    if (draco.empty() || plain.empty()) return;
    auto d = importGltf(draco);
    auto p = importGltf(plain);
    auto dm = collect(*d.world).meshes, pm = collect(*p.world).meshes;
    REQUIRE(dm.size() == 1);
    REQUIRE(pm.size() == 1);
    // The accessors say 24 vertices and 36 indices; draco must have produced exactly those.
    CHECK(dm[0]->getVertexBuffer()->getVertexCount() == 24);
    CHECK(dm[0]->getIndexBuffer(0)->getIndexCount() == 36);
    CHECK(triangleSoup(*dm[0]) == triangleSoup(*pm[0]));
    // Normals: every decoded vertex's normal is a unit axis vector, as the plain Box's are.
    const auto& n = *dm[0]->getVertexBuffer()->getNormals();
    for (int v = 0; v < n.getVertexCount(); ++v) {
        const glm::vec3 nv(n.getFloat(v, 0), n.getFloat(v, 1), n.getFloat(v, 2));
        INFO("normal " << v << " = " << nv.x << ", " << nv.y << ", " << nv.z);
        CHECK(std::fabs(glm::length(nv) - 1.0f) < 1e-2f);
        CHECK(std::max({std::fabs(nv.x), std::fabs(nv.y), std::fabs(nv.z)}) > 0.99f);
    }
}

TEST_CASE("GltfDraco: Draco variants render like the plain ones", "[loaders][gltf][draco][render]") {
    // Quantised positions move edges by at most a pixel at 128×128: allow a mean
    // channel difference of 1 and at most 2 % of the pixels differing by > 24.
    for (const std::string model : {"Box", "RiggedSimple", "RiggedFigure"}) {
        INFO(model);
        const fs::path draco = sample(model + "/glTF-Draco/" + model + ".gltf");
        const fs::path plain = sample(model + "/glTF/" + model + ".gltf");
        if (draco.empty() || plain.empty()) continue;
        auto a = renderFile(draco, "draco-" + model);
        auto b = renderFile(plain, "plain-" + model);
        const auto diff = compareFrames(*a, *b, 24);
        INFO("mean " << diff.meanDelta << ", differing " << diff.differingFraction);
        CHECK(coveredPixels(*b) > 200); // the model is on screen
        CHECK(diff.meanDelta <= 1.0);
        CHECK(diff.differingFraction <= 0.02);
    }
}

TEST_CASE("GltfDraco: a corrupt payload is refused with the extension's path", "[loaders][gltf][draco][errors]") {
    if (sample("Box/glTF-Draco/Box.gltf").empty()) return;
    // The payload is bufferView 0 (118 bytes at offset 0): point it 8 bytes in,
    // past the "DRACO" magic, so draco sees garbage.
    const auto file = editedBox("corrupt", [](nlohmann::json& j) {
        j["bufferViews"][0]["byteOffset"] = 8;
        j["bufferViews"][0]["byteLength"] = 110;
    });
    const auto e = errorOf(file);
    CHECK(e.kind() == ImportError::Kind::Malformed);
    CHECK(e.jsonPath() == "/meshes/0/primitives/0/extensions/KHR_draco_mesh_compression");
}

TEST_CASE("GltfDraco: accessors that disagree with the decoded mesh are refused", "[loaders][gltf][draco][errors]") {
    if (sample("Box/glTF-Draco/Box.gltf").empty()) return;
    SECTION("vertex count") {
        const auto e = errorOf(editedBox("count", [](nlohmann::json& j) { j["accessors"][2]["count"] = 23; }));
        CHECK(e.jsonPath() == "/accessors/2/count");
        CHECK(e.problem().find("24 points") != std::string::npos);
    }
    SECTION("index count") {
        const auto e = errorOf(editedBox("indices", [](nlohmann::json& j) { j["accessors"][0]["count"] = 33; }));
        CHECK(e.jsonPath() == "/accessors/0/count");
    }
    SECTION("type") {
        // A VEC4 NORMAL is refused by the schema check before draco decodes: the
        // attribute's own rule (NORMAL is VEC3) names the attribute.
        const auto e = errorOf(editedBox("type", [](nlohmann::json& j) { j["accessors"][1]["type"] = "VEC4"; }));
        CHECK(e.jsonPath() == "/meshes/0/primitives/0/attributes/NORMAL");
    }
    SECTION("componentType: floats decoded, integers declared") {
        const auto e = errorOf(editedBox("ctype", [](nlohmann::json& j) { j["accessors"][2]["componentType"] = 5123; }));
        CHECK(e.jsonPath() == "/accessors/2/componentType");
    }
    SECTION("an attribute id draco does not have") {
        const auto e = errorOf(editedBox("id", [](nlohmann::json& j) {
            j["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"]["attributes"]["NORMAL"] = 7;
        }));
        CHECK(e.jsonPath() == "/meshes/0/primitives/0/extensions/KHR_draco_mesh_compression/attributes/NORMAL");
    }
}
