// GltfAnimation: glTF animations → AnimationControllers. A file written here with
// LINEAR, STEP, rotation LINEAR (the shortest arc, though the keys are written on
// opposite hemispheres), CUBICSPLINE with non-zero tangents (the glTF Appendix C
// Hermite written out here), sub-millisecond keys and two animations; the stored
// pose before apply(); the corpus animations; bad samplers.
#include "GltfTestFile.h"
#include "LoaderTestUtil.h"

#include <engine/World.h>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cmath>

using namespace loaders_test;

namespace {

const float PI = 3.14159265358979f;

tessera::Group* group(tessera::Group& g, const std::string& name) {
    if (g.getName() == name) return &g;
    for (const auto& c : g.children())
        if (auto* cg = dynamic_cast<tessera::Group*>(c.get()))
            if (auto* hit = group(*cg, name)) return hit;
    return nullptr;
}

glm::vec3 translation(tessera::Group& g) { return g.getTranslation(); }

void requireNear(const glm::vec3& a, const glm::vec3& b, float eps = 1e-5f) {
    INFO("(" << a.x << ", " << a.y << ", " << a.z << ") vs (" << b.x << ", " << b.y << ", " << b.z << ")");
    REQUIRE(glm::length(a - b) < eps);
}

/// Animation 0 "moves": node "a" translation LINEAR (0,0,0) → (2,4,6) → (2,4,6) at 0, 1, 2 s;
/// its scale STEP (1,1,1) → (2,3,4) at 0, 1 s; its rotation LINEAR from the identity to
/// −q(90° about z) at 0, 1 s. Node "b" translation CUBICSPLINE at 0 and 2 s: values (0,0,0)
/// and (4,0,2), out-tangent of key 0 (1,0,−2), in-tangent of key 1 (3,0,0) (the other two
/// are 9s and must not matter). Animation 1 "other": node "a" translation STEP, one key (7,7,7).
/// Animation 2 "fast": node "c" x from 0 to 1 between 0.1 ms and 0.3 ms.
GltfTestFile animationFile() {
    GltfTestFile f;
    f.doc["nodes"] = {{{"name", "a"}, {"translation", {5, 5, 5}}},
                      {{"name", "b"}},
                      {{"name", "c"}}};
    f.doc["scenes"] = {{{"nodes", {0, 1, 2}}}};
    const float h = std::sin(PI / 4);
    const int t012 = f.floats({0, 1, 2}, "SCALAR"), t01 = f.floats({0, 1}, "SCALAR"), t02 = f.floats({0, 2}, "SCALAR");
    const int move = f.floats({0, 0, 0, 2, 4, 6, 2, 4, 6}, "VEC3");
    const int scale = f.floats({1, 1, 1, 2, 3, 4}, "VEC3");
    const int turn = f.floats({0, 0, 0, 1, 0, 0, -h, -h}, "VEC4");
    const int cubic = f.floats({9, 9, 9, 0, 0, 0, 1, 0, -2, 3, 0, 0, 4, 0, 2, 9, 9, 9}, "VEC3");
    auto channel = [](int sampler, int node, const char* path) {
        return nlohmann::json{{"sampler", sampler}, {"target", {{"node", node}, {"path", path}}}};
    };
    nlohmann::json moves = {{"name", "moves"},
                            {"samplers",
                             {{{"input", t012}, {"output", move}},
                              {{"input", t01}, {"output", scale}, {"interpolation", "STEP"}},
                              {{"input", t01}, {"output", turn}, {"interpolation", "LINEAR"}},
                              {{"input", t02}, {"output", cubic}, {"interpolation", "CUBICSPLINE"}}}},
                            {"channels",
                             {channel(0, 0, "translation"), channel(1, 0, "scale"), channel(2, 0, "rotation"),
                              channel(3, 1, "translation")}}};
    nlohmann::json other = {{"name", "other"},
                            {"samplers", {{{"input", f.floats({0}, "SCALAR")},
                                           {"output", f.floats({7, 7, 7}, "VEC3")},
                                           {"interpolation", "STEP"}}}},
                            {"channels", {channel(0, 0, "translation")}}};
    nlohmann::json fast = {{"name", "fast"},
                           {"samplers", {{{"input", f.floats({0.0001f, 0.0003f}, "SCALAR")},
                                          {"output", f.floats({0, 0, 0, 1, 0, 0}, "VEC3")}}}},
                           {"channels", {channel(0, 2, "translation")}}};
    f.doc["animations"] = {moves, other, fast};
    return f;
}

/// glTF 2.0 Appendix C, per component: Δ = t_{k+1} − t_k, s = (t − t_k)/Δ.
glm::vec3 gltfCubic(float s, float delta, glm::vec3 v0, glm::vec3 b0, glm::vec3 v1, glm::vec3 a1) {
    const float s2 = s * s, s3 = s2 * s;
    return (2 * s3 - 3 * s2 + 1) * v0 + (s3 - 2 * s2 + s) * delta * b0 + (-2 * s3 + 3 * s2) * v1 +
           (s3 - s2) * delta * a1;
}

} // namespace

TEST_CASE("GltfAnimation: channels and samplers at given times match the glTF formulas", "[loaders][gltf][animation]") {
    auto scene = tessera::loaders::importGltf(animationFile().write("animation.gltf"));
    for (const auto& w : scene.diagnostics.warnings) FAIL_CHECK("warning: " << w.message);
    REQUIRE(scene.animations.size() == 3);
    CHECK(scene.animations[0].name == "moves");
    CHECK(scene.animations[0].duration == 2.0f);
    CHECK(scene.animations[2].duration == 0.0003f);
    tessera::Group& a = *group(*scene.world, "a");
    tessera::Group& b = *group(*scene.world, "b");
    tessera::Group& c = *group(*scene.world, "c");

    // Before any apply(): the stored pose, whatever the world is animated to.
    scene.world->animate(1500);
    requireNear(translation(a), {5, 5, 5});
    CHECK(a.getOrientationQuat() == glm::quat(1, 0, 0, 0));

    scene.apply(0, 0.5f);
    requireNear(translation(a), {1, 2, 3});    // LINEAR halfway in [0, 1]
    requireNear(a.getScale(), {1, 1, 1});      // STEP: still key 0
    // The shortest arc: 45° about z, though key 1 was written as −q(90°).
    const glm::quat q = a.getOrientationQuat();
    const glm::quat expected = glm::angleAxis(PI / 4, glm::vec3(0, 0, 1));
    CHECK(std::fabs(glm::dot(q, expected)) == Approx(1.0f).epsilon(1e-5));
    requireNear(translation(b), gltfCubic(0.25f, 2.0f, {0, 0, 0}, {1, 0, -2}, {4, 0, 2}, {3, 0, 0}));

    scene.apply(0, 1.5f);
    requireNear(translation(a), {2, 4, 6});
    requireNear(a.getScale(), {2, 3, 4}); // STEP: key 1 from 1 s on
    requireNear(translation(b), gltfCubic(0.75f, 2.0f, {0, 0, 0}, {1, 0, -2}, {4, 0, 2}, {3, 0, 0}));
    scene.apply(0, 0.999f);
    requireNear(a.getScale(), {1, 1, 1});
    scene.apply(0, 5.0f); // after the last key: the last values
    requireNear(translation(a), {2, 4, 6});
    requireNear(translation(b), {4, 0, 2});

    // Another animation: only its controller counts.
    scene.apply(1, 0.0f);
    requireNear(translation(a), {7, 7, 7});
    CHECK(scene.animations[0].controller->getWeight() == 0.0f);

    // Sub-millisecond keys: halfway between 0.1 ms and 0.3 ms.
    scene.apply(2, 0.0002f);
    requireNear(translation(c), {0.5f, 0, 0}, 1e-4f);

    // Played through world time (ms), as M3G does: weight 1, position 0 at world 0.
    scene.animations[1].controller->setWeight(0.0f);
    scene.animations[0].controller->setWeight(1.0f);
    scene.animations[0].controller->setPosition(0.0f, 0);
    scene.world->animate(250);
    requireNear(translation(a), {0.5f, 1, 1.5f});

    CHECK_THROWS_AS(scene.apply(3, 0.0f), tessera::Error);
}

TEST_CASE("GltfAnimation: the corpus animations import without 'not supported'", "[loaders][gltf][animation][corpus]") {
    for (const char* file : {"AnimatedCube/glTF/AnimatedCube.gltf", "BoxAnimated/glTF/BoxAnimated.gltf",
                             "InterpolationTest/glTF/InterpolationTest.gltf", "AnimatedTriangle/glTF/AnimatedTriangle.gltf"}) {
        INFO(file);
        auto imported = importSampleFully(file);
        if (!imported) continue;
        auto& scene = *imported;
        REQUIRE(!scene.animations.empty());
        for (std::size_t i = 0; i < scene.animations.size(); ++i) {
            CHECK(scene.animations[i].duration > 0.0f);
            scene.apply(i, 0.5f * scene.animations[i].duration);
        }
    }
}

TEST_CASE("GltfAnimation: bad samplers are refused with their JSON path", "[loaders][gltf][animation][errors]") {
    {
        GltfTestFile f = animationFile();
        const int in = f.floats({0, 1, 0.5f}, "SCALAR");
        f.doc["animations"][0]["samplers"][0]["input"] = in;
        requireImportError(f.write("anim_decreasing.gltf"), "/animations/0/samplers/0/input",
                           "accessor " + std::to_string(in) +
                               ": time 0.500000 (element 2) is not greater than the previous 1.000000 (times must "
                               "increase strictly)");
    }
    {
        GltfTestFile f = animationFile();
        const int out = f.floats({0, 0, 0, 1, 1, 1}, "VEC3");
        f.doc["animations"][0]["samplers"][0]["output"] = out;
        requireImportError(f.write("anim_count.gltf"), "/animations/0/samplers/0/output",
                           "accessor " + std::to_string(out) + " has 2 elements, channel 0 needs 3 (input count 3)");
    }
    {
        GltfTestFile f = animationFile();
        const int out = f.floats({0, 0, 0, 1, 1, 1}, "VEC3");
        f.doc["animations"][0]["samplers"][3]["output"] = out;
        requireImportError(f.write("anim_cubic_count.gltf"), "/animations/0/samplers/3/output",
                           "accessor " + std::to_string(out) +
                               " has 2 elements, channel 3 needs 6 (input count 2 × 3 for CUBICSPLINE)");
    }
    {
        GltfTestFile f = animationFile();
        f.doc["animations"][0]["channels"][1]["target"]["node"] = 9;
        requireImportError(f.write("anim_node.gltf"), "/animations/0/channels/1/target/node",
                           "node 9 does not exist (the file has 3)");
    }
}
