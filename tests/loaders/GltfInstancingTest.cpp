// EXT_mesh_gpu_instancing: the corpus's SimpleInstancing (125 cubes) imports as
// one Group per instance carrying that instance's TRS, read here straight from
// the .bin, each holding a Mesh that shares the VertexBuffer, IndexBuffer and
// Appearance; it renders its instances; counts above maxInstances and
// mismatched accessors are refused with the extension's JSON path.
#include "LoaderTestUtil.h"
#include "RenderCompare.h"

#include <loaders/ImportError.h>

#include <nlohmann/json.hpp>

#include <cstring>
#include <fstream>
#include <functional>
#include <set>

using namespace loaders_test;
using tessera::loaders::ImportError;
using tessera::loaders::importGltf;
namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

const char* MODEL = "SimpleInstancing/glTF/SimpleInstancing.gltf";

json readJson(const fs::path& p) {
    std::ifstream in(p);
    return json::parse(in);
}

/// Floats of accessor `a` (tightly packed FLOAT data), read from the .bin directly.
std::vector<float> floatsOf(const fs::path& gltf, int a) {
    const json j = readJson(gltf);
    const json& acc = j["accessors"][std::size_t(a)];
    const json& view = j["bufferViews"][acc["bufferView"].get<std::size_t>()];
    const int comps = acc["type"] == "VEC3" ? 3 : 4;
    const std::size_t n = acc["count"].get<std::size_t>() * std::size_t(comps);
    std::ifstream bin(gltf.parent_path() / j["buffers"][0]["uri"].get<std::string>(), std::ios::binary);
    bin.seekg(std::streamoff(view.value("byteOffset", 0) + acc.value("byteOffset", 0)));
    std::vector<float> out(n);
    bin.read(reinterpret_cast<char*>(out.data()), std::streamsize(n * 4));
    return out;
}

fs::path edited(const std::string& name, const std::function<void(json&)>& edit) {
    const fs::path src = sample(MODEL);
    const fs::path dir = fs::path(TESSERA_LOADERS_TEST_OUTPUT) / ("instancing-" + name);
    fs::create_directories(dir);
    fs::copy_file(src.parent_path() / "SimpleInstancing_data.bin", dir / "SimpleInstancing_data.bin",
                  fs::copy_options::overwrite_existing);
    json j = readJson(src);
    edit(j);
    std::ofstream(dir / "SimpleInstancing.gltf") << j.dump(1);
    return dir / "SimpleInstancing.gltf";
}

} // namespace

TEST_CASE("GltfInstancing: one Group with the instance's TRS and a shared Mesh per instance",
          "[loaders][gltf][instancing]") {
    const fs::path file = sample(MODEL);
    if (file.empty()) return;
    auto r = importGltf(file);
    auto c = collect(*r.world);
    REQUIRE(c.meshes.size() == 125);
    // Accessors 3, 4, 5 of the file: TRANSLATION, ROTATION (x, y, z, w), SCALE.
    const auto t = floatsOf(file, 3), q = floatsOf(file, 4), s = floatsOf(file, 5);
    REQUIRE(t.size() == 375);
    std::set<const tessera::Group*> parents;
    for (std::size_t i = 0; i < c.meshes.size(); ++i) {
        INFO("instance " << i);
        const tessera::Mesh& m = *c.meshes[i];
        CHECK(m.getVertexBuffer() == c.meshes[0]->getVertexBuffer());
        CHECK(m.getIndexBuffer(0) == c.meshes[0]->getIndexBuffer(0));
        CHECK(m.getAppearance(0) == c.meshes[0]->getAppearance(0));
        auto* g = dynamic_cast<tessera::Group*>(m.getParent());
        REQUIRE(g);
        parents.insert(g);
        CHECK(g->getTranslation() == glm::vec3(t[3 * i], t[3 * i + 1], t[3 * i + 2]));
        CHECK(g->getScale() == glm::vec3(s[3 * i], s[3 * i + 1], s[3 * i + 2]));
        // The file's quaternions are unit to float precision; a sign flip is the same rotation.
        const glm::quat o = g->getOrientationQuat();
        const float dot = o.x * q[4 * i] + o.y * q[4 * i + 1] + o.z * q[4 * i + 2] + o.w * q[4 * i + 3];
        CHECK(std::fabs(std::fabs(dot) - 1.0f) < 1e-5f);
        // The instance groups hang under the node's own Group.
        CHECK(g->getParent() == c.meshes[0]->getParent()->getParent());
    }
    CHECK(parents.size() == 125);
}

TEST_CASE("GltfInstancing: SimpleInstancing renders its instances", "[loaders][gltf][instancing][render]") {
    const fs::path file = sample(MODEL);
    if (file.empty()) return;
    auto image = renderFile(file, "instancing-simple", 256);
    // 125 cubes on a 5 × 5 × 5 lattice, seen by the default camera: a large part of
    // the frame is covered, far more than a single cube at the origin would.
    auto one = edited("one", [](json& j) { j["nodes"][0].erase("extensions"); });
    auto single = renderFile(one, "instancing-single", 256);
    CHECK(coveredPixels(*image) > 256 * 256 / 8);
    CHECK(coveredPixels(*single) > 0);
    CHECK(coveredPixels(*image) != coveredPixels(*single));
}

TEST_CASE("GltfInstancing: limits and bad accessors", "[loaders][gltf][instancing][errors]") {
    const fs::path file = sample(MODEL);
    if (file.empty()) return;
    const std::string base = "/nodes/0/extensions/EXT_mesh_gpu_instancing/attributes/";
    SECTION("more instances than maxInstances") {
        tessera::loaders::ImportOptions o;
        o.maxInstances = 124;
        try {
            importGltf(file, o);
            FAIL("imported");
        } catch (const ImportError& e) {
            CHECK(e.kind() == ImportError::Kind::LimitExceeded);
            CHECK(e.jsonPath().rfind(base, 0) == 0);
        }
        o.maxInstances = 125;
        CHECK_NOTHROW(importGltf(file, o));
    }
    SECTION("counts that differ") {
        auto f = edited("count", [](json& j) { j["accessors"][5]["count"] = 124; });
        try {
            importGltf(f);
            FAIL("imported");
        } catch (const ImportError& e) {
            CHECK(e.kind() == ImportError::Kind::Malformed);
            CHECK(e.jsonPath() == base + "SCALE");
        }
    }
    SECTION("a ROTATION that is not VEC4") {
        auto f = edited("type", [](json& j) {
            j["nodes"][0]["extensions"]["EXT_mesh_gpu_instancing"]["attributes"]["ROTATION"] = 5;
        });
        try {
            importGltf(f);
            FAIL("imported");
        } catch (const ImportError& e) {
            CHECK(e.jsonPath() == base + "ROTATION");
        }
    }
}
