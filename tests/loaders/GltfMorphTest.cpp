// GltfMorph: glTF morph targets → MorphingMesh. A triangle with a dense and a
// sparse target written here; the blended R = B + Σ wᵢ·dᵢ worked out by hand for
// the mesh's default weights, a node's own weights and an animated weights
// channel; the corpus morph models; bad weights.
#include "GltfTestFile.h"
#include "LoaderTestUtil.h"

#include <engine/MorphingMesh.h>

#include <glm/geometric.hpp>

using namespace loaders_test;

namespace {

/// Mesh 0: B = (0,0,0), (1,0,0), (0,1,0), normals (0,0,1). Target 0 moves POSITION by
/// (0,0,1), 0, (0,0,2); target 1 (sparse) moves vertex 1 by (1,1,0), and every NORMAL
/// by (1,0,−1). mesh.weights (0.5, 0.25); node 0 keeps them, node 1 has (1, −1).
/// Animation 0: node 0's weights from (0, 0) at 0 s to (1, 1) at 2 s, LINEAR.
GltfTestFile morphFile() {
    GltfTestFile f;
    const int pos = f.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
    const int nrm = f.floats({0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3");
    const int d0 = f.floats({0, 0, 1, 0, 0, 0, 0, 0, 2}, "VEC3");
    const int d1 = f.sparseFloats(3, "VEC3", {1}, {1, 1, 0});
    const int n1 = f.floats({1, 0, -1, 1, 0, -1, 1, 0, -1}, "VEC3");
    nlohmann::json prim = {{"attributes", {{"POSITION", pos}, {"NORMAL", nrm}}},
                           {"targets", {{{"POSITION", d0}}, {{"POSITION", d1}, {"NORMAL", n1}}}}};
    f.doc["meshes"] = {{{"primitives", {prim}}, {"weights", {0.5, 0.25}}}};
    f.doc["nodes"] = {{{"name", "defaults"}, {"mesh", 0}}, {{"name", "own"}, {"mesh", 0}, {"weights", {1, -1}}}};
    f.doc["scenes"] = {{{"nodes", {0, 1}}}};
    const int times = f.floats({0, 2}, "SCALAR");
    const int values = f.floats({0, 0, 1, 1}, "SCALAR");
    f.doc["animations"] = {{{"samplers", {{{"input", times}, {"output", values}}}},
                            {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "weights"}}}}}}}};
    return f;
}

/// R = B + Σ wᵢ·(Tᵢ − B) (MorphingMesh.h) for one array of vertex v.
glm::vec3 blended(const tessera::MorphingMesh& m, bool normals, int v) {
    auto array = [normals](const tessera::VertexBuffer& b) {
        return normals ? b.getNormals().get() : b.getPositions().get();
    };
    auto at = [&](const tessera::VertexBuffer& b) {
        const tessera::VertexArray* a = array(b);
        return glm::vec3(a->getFloat(v, 0), a->getFloat(v, 1), a->getFloat(v, 2));
    };
    const glm::vec3 base = at(*m.getVertexBuffer());
    glm::vec3 r = base;
    for (int i = 0; i < m.getMorphTargetCount(); ++i)
        r += m.getWeights()[std::size_t(i)] * (at(*m.getMorphTarget(i)) - base);
    return r;
}

void requireNear(const glm::vec3& a, const glm::vec3& b) {
    INFO("(" << a.x << ", " << a.y << ", " << a.z << ") vs (" << b.x << ", " << b.y << ", " << b.z << ")");
    REQUIRE(glm::length(a - b) < 1e-6f);
}

std::vector<tessera::MorphingMesh*> morphs(tessera::World& w) {
    std::vector<tessera::MorphingMesh*> out;
    for (tessera::Mesh* m : collect(w).meshes)
        if (auto* mm = dynamic_cast<tessera::MorphingMesh*>(m)) out.push_back(mm);
    return out;
}

} // namespace

TEST_CASE("GltfMorph: targets, default and node weights give the hand-computed blend", "[loaders][gltf][morph]") {
    auto scene = tessera::loaders::importGltf(morphFile().write("morph.gltf"));
    for (const auto& w : scene.diagnostics.warnings) FAIL_CHECK("warning: " << w.message);
    auto m = morphs(*scene.world);
    REQUIRE(m.size() == 2);
    REQUIRE(m[0]->getMorphTargetCount() == 2);
    CHECK(m[0]->getWeights() == std::vector<float>{0.5f, 0.25f});
    CHECK(m[1]->getWeights() == std::vector<float>{1.0f, -1.0f});
    // Node 0: B + 0.5·d₀ + 0.25·d₁.
    requireNear(blended(*m[0], false, 0), {0, 0, 0.5f});
    requireNear(blended(*m[0], false, 1), {1.25f, 0.25f, 0});
    requireNear(blended(*m[0], false, 2), {0, 1, 1});
    requireNear(blended(*m[0], true, 2), {0.25f, 0, 0.75f});
    // Node 1: B + d₀ − d₁.
    requireNear(blended(*m[1], false, 0), {0, 0, 1});
    requireNear(blended(*m[1], false, 1), {0, -1, 0});
    requireNear(blended(*m[1], true, 0), {-1, 0, 2});

    // The weights channel at 0.5 s: a quarter of the way from (0, 0) to (1, 1).
    REQUIRE(scene.animations.size() == 1);
    scene.apply(0, 0.5f);
    CHECK(m[0]->getWeights() == std::vector<float>{0.25f, 0.25f});
    CHECK(m[1]->getWeights() == std::vector<float>{1.0f, -1.0f}); // not animated
    requireNear(blended(*m[0], false, 1), {1.25f, 0.25f, 0});
    requireNear(blended(*m[0], false, 2), {0, 1, 0.5f});
}

TEST_CASE("GltfMorph: the corpus morph models import morphing, without 'not supported'", "[loaders][gltf][morph][corpus]") {
    for (const char* file : {"SimpleMorph/glTF/SimpleMorph.gltf", "AnimatedMorphCube/glTF/AnimatedMorphCube.gltf",
                             "AnimatedMorphCube/glTF-Quantized/AnimatedMorphCube.gltf",
                             "MorphStressTest/glTF-Binary/MorphStressTest.glb"}) {
        INFO(file);
        auto imported = importSampleFully(file);
        if (!imported) continue;
        auto& scene = *imported;
        CHECK(!morphs(*scene.world).empty());
        CHECK(!scene.animations.empty());
    }
}

TEST_CASE("GltfMorph: weights that do not match the targets are refused", "[loaders][gltf][morph][errors]") {
    GltfTestFile f = morphFile();
    f.doc["nodes"][1]["weights"] = {1};
    try {
        tessera::loaders::importGltf(f.write("morph_bad_weights.gltf"));
        FAIL("no ImportError");
    } catch (const tessera::loaders::ImportError& e) {
        CHECK(e.jsonPath() == "/nodes/1/weights");
        CHECK(e.problem() == "1 weights for 2 morph targets");
    }
}
