// GltfSkin: glTF skins → SkinnedMesh. A two-joint skin written here, with the
// skinned positions v' = Σ wᵢ·Jᵢ·IBMᵢ·v worked out by hand (the node transform of
// the skinned mesh ignored, as glTF says), with and without NORMAL (un-indexed
// vertices), moved by an animation of a joint; the corpus skins; bad skins.
#include "GltfTestFile.h"
#include "LoaderTestUtil.h"

#include <engine/SkinnedMesh.h>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <functional>
#include <map>

using namespace loaders_test;
using Kind = tessera::loaders::ImportError::Kind;

namespace {

const float S = std::sqrt(0.5f);

/// Node 0 (translated by 10 in x, which glTF ignores) draws mesh 0 with skin 0;
/// joint 0 = node 1 at (0, 1, 0), joint 1 = node 2, its child, at (1, 0, 0) turned
/// 90° about z. IBM 0 = translate(0, −1, 0), IBM 1 = identity. Animation 0 turns
/// node 2 back to no rotation at t = 1 s (LINEAR → SLERP).
GltfTestFile skinFile(bool normals, const std::function<void(GltfTestFile&)>& edit = {}) {
    GltfTestFile f;
    const int pos = f.floats({0, 0, 0, 1, 0, 0, 0, 2, 0}, "VEC3");
    const int joints = f.unsignedInts({0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0}, "VEC4", 8);
    const int weights = f.floats({1, 0, 0, 0, 1, 0, 0, 0, 0.5f, 0.5f, 0, 0}, "VEC4");
    const int ibm = f.floats({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 1, // translate(0, −1, 0)
                              1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1},
                             "MAT4");
    nlohmann::json prim = {{"attributes", {{"POSITION", pos}, {"JOINTS_0", joints}, {"WEIGHTS_0", weights}}}};
    if (normals) prim["attributes"]["NORMAL"] = f.floats({0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3");
    else prim["indices"] = f.unsignedInts({2, 0, 1}, "SCALAR", 16);
    f.doc["meshes"] = {{{"primitives", {prim}}}};
    f.doc["skins"] = {{{"joints", {1, 2}}, {"inverseBindMatrices", ibm}}};
    f.doc["nodes"] = {{{"name", "skinned"}, {"mesh", 0}, {"skin", 0}, {"translation", {10, 0, 0}}},
                      {{"name", "root joint"}, {"translation", {0, 1, 0}}, {"children", {2}}},
                      {{"name", "child joint"}, {"translation", {1, 0, 0}}, {"rotation", {0, 0, S, S}}}};
    f.doc["scenes"] = {{{"nodes", {0, 1}}}};
    const int times = f.floats({0, 1}, "SCALAR");
    const int rotations = f.floats({0, 0, S, S, 0, 0, 0, 1}, "VEC4");
    f.doc["animations"] = {{{"samplers", {{{"input", times}, {"output", rotations}}}},
                            {"channels", {{{"sampler", 0}, {"target", {{"node", 2}, {"path", "rotation"}}}}}}}};
    if (edit) edit(f);
    return f;
}

tessera::SkinnedMesh* findSkinned(tessera::World& world) {
    for (tessera::Mesh* m : collect(world).meshes)
        if (auto* s = dynamic_cast<tessera::SkinnedMesh*>(m)) return s;
    return nullptr;
}

/// v' = Σ wᵢ · Jᵢ · IBMᵢ · v (SkinnedMesh.h), for every vertex, keyed by its rest position.
std::map<std::tuple<float, float, float>, glm::vec3> skinned(const tessera::SkinnedMesh& m) {
    std::map<std::tuple<float, float, float>, glm::vec3> out;
    const auto& vb = *m.getVertexBuffer();
    for (int v = 0; v < vb.getVertexCount(); ++v) {
        const glm::vec4 p(vb.getPositions()->getFloat(v, 0), vb.getPositions()->getFloat(v, 1),
                          vb.getPositions()->getFloat(v, 2), 1.0f);
        glm::vec4 sum(0.0f);
        for (int c = 0; c < 4; ++c) {
            const float w = m.getJointWeights()->getFloat(v, c);
            const auto j = std::size_t(m.getJointIndices()->getFloat(v, c));
            glm::mat4 toMesh(1.0f);
            REQUIRE(m.getBoneToMesh(*m.getJoints()[j], toMesh));
            sum += w * (toMesh * m.getInverseBindMatrices()[j] * p);
        }
        out[{p.x, p.y, p.z}] = glm::vec3(sum);
    }
    return out;
}

void requireNear(const glm::vec3& a, const glm::vec3& b) {
    INFO("(" << a.x << ", " << a.y << ", " << a.z << ") vs (" << b.x << ", " << b.y << ", " << b.z << ")");
    REQUIRE(glm::length(a - b) < 1e-5f);
}

} // namespace

TEST_CASE("GltfSkin: joints, inverse bind matrices and weights give the hand-computed pose", "[loaders][gltf][skin]") {
    for (bool normals : {true, false}) {
        INFO("NORMAL: " << normals);
        auto scene = tessera::loaders::importGltf(skinFile(normals).write(normals ? "skin_n.gltf" : "skin.gltf"));
        for (const auto& w : scene.diagnostics.warnings) FAIL_CHECK("warning: " << w.message);
        tessera::SkinnedMesh* m = findSkinned(*scene.world);
        REQUIRE(m);
        // At the World's root with an identity transform: node 0's translation is ignored.
        CHECK(m->getParent() == scene.world.get());
        CHECK(m->getCompositeTransform() == glm::mat4(1.0f));
        REQUIRE(m->getJoints().size() == 2);
        CHECK(m->getJoints()[0]->getName() == "root joint");
        CHECK(m->getVertexBuffer()->getVertexCount() == 3);

        // Still (stored) pose. J₀ = T(0,1,0), J₀·IBM₀ = I. J₁ = T(0,1,0)·T(1,0,0)·Rz(90°):
        // (x, y, z) ↦ (1 − y, 1 + x, z).
        auto pose = skinned(*m);
        requireNear(pose[{0, 0, 0}], {0, 0, 0});     // joint 0 only: unchanged
        requireNear(pose[{1, 0, 0}], {1, 2, 0});     // joint 1 only
        requireNear(pose[{0, 2, 0}], {-0.5f, 1.5f, 0}); // ½·(0, 2, 0) + ½·(−1, 1, 0)

        // The animation at 1 s: joint 1 unrotated, J₁ = T(1, 1, 0). Through the mirror skeleton.
        REQUIRE(scene.animations.size() == 1);
        scene.apply(0, 1.0f);
        pose = skinned(*m);
        requireNear(pose[{1, 0, 0}], {2, 1, 0});
        requireNear(pose[{0, 2, 0}], {0.5f, 2.5f, 0}); // ½·(0, 2, 0) + ½·(1, 3, 0)
        // Halfway, 45°: J₁·(1, 0, 0) = (1 + cos45°, 1 + sin45°, 0).
        scene.apply(0, 0.5f);
        requireNear(skinned(*m)[{1, 0, 0}], {1 + S, 1 + S, 0});
    }
}

TEST_CASE("GltfSkin: the corpus skins import skinned, without 'not supported'", "[loaders][gltf][skin][corpus]") {
    for (const char* file : {"SimpleSkin/glTF/SimpleSkin.gltf", "RiggedSimple/glTF/RiggedSimple.gltf",
                             "CesiumMan/glTF/CesiumMan.gltf", "Fox/glTF/Fox.gltf",
                             "RecursiveSkeletons/glTF-Binary/RecursiveSkeletons.glb"}) {
        INFO(file);
        auto imported = importSampleFully(file);
        if (!imported) continue;
        auto& scene = *imported;
        CHECK(findSkinned(*scene.world) != nullptr);
        CHECK(!scene.animations.empty());
    }
}

TEST_CASE("GltfSkin: bad skins are refused with their JSON path", "[loaders][gltf][skin][errors]") {
    requireImportError(skinFile(true, [](GltfTestFile& f) { f.doc["skins"][0]["joints"] = {1, 7}; })
                           .write("skin_bad_joint.gltf"),
                       "/skins/0/joints/1", "node 7 does not exist (the file has 3)", Kind::Malformed);
    requireImportError(skinFile(true, [](GltfTestFile& f) { f.doc["skins"][0]["joints"] = {2, 2}; })
                           .write("skin_twice.gltf"),
                       "/skins/0/joints/1", "node 2 is listed twice", Kind::Malformed);
    // Vertex 1 uses joint 2 of a two-joint skin, with weight 1.
    GltfTestFile f = skinFile(true, [](GltfTestFile& g) {
        g.doc["meshes"][0]["primitives"][0]["attributes"]["JOINTS_0"] =
            g.unsignedInts({0, 0, 0, 0, 2, 0, 0, 0, 0, 1, 0, 0}, "VEC4", 16);
    });
    requireImportError(f.write("skin_joint_range.gltf"), "/meshes/0/primitives/0/attributes/JOINTS_0",
                       "vertex 1 uses joint 2, skin 0 has 2", Kind::Malformed);
    GltfTestFile g = skinFile(true, [](GltfTestFile& h) {
        h.doc["skins"][0]["inverseBindMatrices"] = h.floats(std::vector<float>(16, 0.0f), "MAT4");
    });
    const int ibm = g.doc["skins"][0]["inverseBindMatrices"].get<int>();
    requireImportError(g.write("skin_ibm_count.gltf"), "/skins/0/inverseBindMatrices",
                       "accessor " + std::to_string(ibm) + " has 1 matrices for 2 joints", Kind::Malformed);
}
