// GltfExportAnimation: exportGltf writes AnimationControllers as glTF animations.
// The expectation is independent of the writer: the engine's own animate() of the
// scene that was written, against importGltf()'s apply() of what was read back, at
// times before, between, on and after the keyframes. Also import → export → import
// of the corpus's animated files (the same pose from apply(i, t) both times), and
// the refusals, each naming the object and what glTF lacks.
#include "AnimatedScene.h"
#include "LoaderTestUtil.h"
#include "SceneCompare.h"

#include <loaders/GltfExporter.h>

#include <engine/Material.h>
#include <engine/MorphingMesh.h>

#include <nlohmann/json.hpp>

#include <fstream>

using namespace loaders_test;
using namespace tessera;
using namespace tessera::loaders;
namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

fs::path out(const std::string& name) { return outputFile("export-animation", name); }

const Node* named(const Node& root, const std::string& name) {
    if (root.getName() == name) return &root;
    if (auto* g = dynamic_cast<const Group*>(&root))
        for (int i = 0; i < g->getChildCount(); ++i)
            if (const Node* n = named(*g->getChild(i), name)) return n;
    return nullptr;
}

/// The first MorphingMesh at or under `root`.
const MorphingMesh* morphIn(const Node& root) {
    if (auto* m = dynamic_cast<const MorphingMesh*>(&root)) return m;
    if (auto* g = dynamic_cast<const Group*>(&root))
        for (int i = 0; i < g->getChildCount(); ++i)
            if (const MorphingMesh* m = morphIn(*g->getChild(i))) return m;
    return nullptr;
}

void requireSamePose(const Node& a, const Node& b) {
    INFO("node '" << a.getName() << "'");
    if (auto* m = dynamic_cast<const MorphingMesh*>(&a)) {
        const MorphingMesh* n = morphIn(b);
        REQUIRE(n);
        compareMorph(*m, *n); // weights and targets
        return;
    }
    for (int c = 0; c < 3; ++c) {
        CHECK(a.getTranslation()[c] == Approx(b.getTranslation()[c]).margin(1e-5));
        CHECK(a.getScale()[c] == Approx(b.getScale()[c]).margin(1e-5));
    }
    // q and −q are the same rotation.
    const glm::quat p = a.getOrientationQuat(), q = b.getOrientationQuat();
    CHECK(std::fabs(glm::dot(p, q)) == Approx(1.0f).margin(1e-5));
}

std::string refusal(World& w) {
    try {
        exportGltf(w, out("refused.gltf"));
    } catch (const tessera::Error& e) {
        CHECK(e.code() == ErrorCode::IllegalArgument);
        return e.what();
    }
    return "(nothing thrown)";
}

} // namespace

TEST_CASE("GltfExportAnimation: an engine-built scene plays the same after export and import",
          "[loaders][gltf][export][animation]") {
    for (const char* file : {"animated.gltf", "animated.glb"}) {
        INFO(file);
        AnimatedScene s;
        exportGltf(*s.world, out(file));
        auto r = importGltf(out(file));
        REQUIRE(r.animations.size() == 2);
        CHECK(r.animations[0].name == "walk");
        CHECK(r.animations[1].name == "bounce");
        CHECK(r.animations[0].duration == Approx(1.0f)); // the last key, 1000 ms
        CHECK(r.animations[1].duration == Approx(0.6f)); // tick 1000 at speed 2 from world 100 ms

        // The animated mesh keeps a node of its own (not folded into a parent).
        const Node* spinner = named(*r.world, "spinner");
        REQUIRE(spinner);
        CHECK(dynamic_cast<const Group*>(spinner));

        struct Played {
            const AnimationController* controller;
            std::vector<const char*> nodes;
        };
        const Played played[] = {{s.walk.get(), {"body", "wrap", "blob"}}, {s.bounce.get(), {"spinner"}}};
        for (std::size_t i = 0; i < 2; ++i)
            for (int ms : {-50, 0, 37, 100, 101, 250, 300, 333, 399, 400, 450, 600, 750, 899, 999, 1000, 5000}) {
                INFO("animation " << i << " at " << ms << " ms");
                s.walk->setWeight(i == 0 ? 1.0f : 0.0f);
                s.bounce->setWeight(i == 1 ? 1.0f : 0.0f);
                s.world->animate(ms);
                r.apply(i, float(ms) / 1000.0f);
                for (const char* name : played[i].nodes) {
                    const Node* a = named(*s.world, name);
                    const Node* b = named(*r.world, name);
                    REQUIRE(a);
                    REQUIRE(b);
                    requireSamePose(*a, *b);
                }
            }
    }
}

TEST_CASE("GltfExportAnimation: what is written — samplers, paths, times in seconds",
          "[loaders][gltf][export][animation]") {
    AnimatedScene s;
    exportGltf(*s.world, out("written.gltf"));
    std::ifstream in(out("written.gltf"));
    const json doc = json::parse(in);
    REQUIRE(doc["animations"].size() == 2);
    const json& walk = doc["animations"][0];
    std::vector<std::string> paths, modes;
    for (const auto& c : walk["channels"]) paths.push_back(c["target"]["path"]);
    for (const auto& sm : walk["samplers"]) modes.push_back(sm["interpolation"]);
    // A node's tracks in the engine's order (by property), then the next node's.
    CHECK(paths == std::vector<std::string>{"rotation", "scale", "translation", "weights", "translation"});
    CHECK(modes == std::vector<std::string>{"LINEAR", "STEP", "LINEAR", "LINEAR", "LINEAR"}); // SLERP: rotation LINEAR
    // Times: the scale's keys at 100, 400, 700 ms; the wrapped range's 2, 3, 0 at 0, 300, 600 ms.
    const json& scaleInput = doc["accessors"][walk["samplers"][1]["input"].get<int>()];
    CHECK(scaleInput["count"] == 3);
    CHECK(scaleInput["min"][0].get<float>() == 0.1f);
    CHECK(scaleInput["max"][0].get<float>() == 0.7f);
    CHECK(doc["accessors"][walk["samplers"][1]["output"].get<int>()]["type"] == "VEC3"); // uniform → three
    // The weights: one scalar per target and key, on the node "blob" is folded into (body's).
    CHECK(walk["channels"][3]["target"]["node"] == walk["channels"][0]["target"]["node"]);
    CHECK(doc["accessors"][walk["samplers"][3]["output"].get<int>()]["count"] == 6);
    CHECK(doc["accessors"][walk["samplers"][3]["output"].get<int>()]["type"] == "SCALAR");
    const json& wrapInput = doc["accessors"][walk["samplers"][4]["input"].get<int>()];
    CHECK(wrapInput["count"] == 3);
    CHECK(wrapInput["max"][0].get<float>() == 0.6f);
    const json& bounce = doc["animations"][1];
    CHECK(bounce["samplers"][0]["interpolation"] == "CUBICSPLINE");
    const json& bounceInput = doc["accessors"][bounce["samplers"][0]["input"].get<int>()];
    CHECK(bounceInput["min"][0].get<float>() == 0.1f); // tick 0 at world 100 ms
    CHECK(bounceInput["max"][0].get<float>() == 0.6f);
    CHECK(doc["accessors"][bounce["samplers"][0]["output"].get<int>()]["count"] == 9); // in, value, out × 3
}

TEST_CASE("GltfExportAnimation: the corpus's animated files play the same after a round trip",
          "[loaders][gltf][export][animation]") {
    const char* files[] = {
        "khronos-sample-assets/BoxAnimated/glTF/BoxAnimated.gltf",
        "khronos-sample-assets/AnimatedCube/glTF/AnimatedCube.gltf",
        "khronos-sample-assets/AnimatedTriangle/glTF/AnimatedTriangle.gltf",
        "khronos-sample-assets/InterpolationTest/glTF/InterpolationTest.gltf",
        "khronos-sample-assets/AnimatedMorphCube/glTF/AnimatedMorphCube.gltf",
        "khronos-sample-assets/AnimatedMorphSphere/glTF/AnimatedMorphSphere.gltf",
        "khronos-sample-assets/SimpleMorph/glTF/SimpleMorph.gltf",
        "khronos-asset-generator/Positive/Animation_Node/Animation_Node_00.gltf",
        "khronos-asset-generator/Positive/Animation_Node/Animation_Node_03.gltf",
        "khronos-asset-generator/Positive/Animation_Node/Animation_Node_05.gltf",
        "khronos-asset-generator/Positive/Animation_SamplerType/Animation_SamplerType_00.gltf",
        "khronos-asset-generator/Positive/Animation_SamplerType/Animation_SamplerType_01.gltf",
        "khronos-asset-generator/Positive/Animation_SamplerType/Animation_SamplerType_02.gltf",
    };
    if (!fs::exists(corpus())) {
        WARN("SKIPPED: the glTF corpus is not at " << corpus().string());
        return;
    }
    for (const char* relative : files) {
        INFO(relative);
        auto first = importGltf(corpus() / relative);
        REQUIRE(!first.animations.empty());
        const fs::path o = out(fs::path(relative).stem().string() + ".glb");
        exportGltf(*first.world, o, exportOptionsFor(first));
        auto second = importGltf(o);
        REQUIRE(second.animations.size() == first.animations.size());
        for (std::size_t i = 0; i < first.animations.size(); ++i) {
            CHECK(second.animations[i].name == first.animations[i].name);
            // The same tick; its float in seconds may be the neighbour of the file's.
            CHECK(second.animations[i].duration == Approx(first.animations[i].duration).epsilon(1e-6));
            const float d = first.animations[i].duration;
            for (float t : {-0.5f, 0.0f, d / 7, d / 3, d / 2, 0.61803f * d, d, d + 1}) {
                INFO("animation " << i << " at " << t << " s");
                first.apply(i, t);
                second.apply(i, t);
                compareNodes(*first.world, *second.world, "");
            }
        }
    }
}

TEST_CASE("GltfExportAnimation: what glTF cannot play as M3G does is refused, naming it",
          "[loaders][gltf][export][animation]") {
    using KS = KeyframeSequence;
    SECTION("LOOP") {
        AnimatedScene s;
        for (int i = 0; i < s.body->getAnimationTrackCount(); ++i)
            if (s.body->getAnimationTrack(i)->getTargetProperty() == AnimationTrack::TRANSLATION)
                s.body->getAnimationTrack(i)->getKeyframeSequence()->setRepeatMode(KS::LOOP);
        CHECK_THAT(refusal(*s.world), Catch::Contains("TRANSLATION of Group 'body'") && Catch::Contains("LOOP"));
    }
    SECTION("an active interval") {
        AnimatedScene s;
        s.walk->setActiveInterval(0, 500);
        CHECK_THAT(refusal(*s.world), Catch::Contains("AnimationController 'walk'") &&
                                          Catch::Contains("active interval"));
    }
    SECTION("speed ≤ 0") {
        AnimatedScene s;
        s.bounce->setSpeed(-1.0f, 0);
        CHECK_THAT(refusal(*s.world), Catch::Contains("AnimationController 'bounce'") && Catch::Contains("speed"));
    }
    SECTION("a keyframe before world time 0") {
        AnimatedScene s;
        s.bounce->setPosition(500.0f, 0); // tick 0 at world time −250 ms
        CHECK_THAT(refusal(*s.world), Catch::Contains("Mesh 'spinner'") && Catch::Contains("keyframe 0") &&
                                          Catch::Contains("glTF times start at 0"));
    }
    SECTION("keyframes one float apart") {
        AnimatedScene s;
        auto seq = AnimatedScene::sequence(KS::LINEAR, 3, {{1000000000, {0, 0, 0}}, {1000000001, {1, 1, 1}}},
                                           1000000001);
        s.track(*s.wrap, seq, AnimationTrack::SCALE, s.walk);
        CHECK_THAT(refusal(*s.world), Catch::Contains("SCALE of Group 'wrap'") &&
                                          Catch::Contains("falls on the glTF time"));
    }
    SECTION("LINEAR orientation, SPLINE, SQUAD") {
        for (const auto mode : {KS::LINEAR, KS::SPLINE, KS::SQUAD}) {
            AnimatedScene s;
            s.track(*s.wrap, AnimatedScene::sequence(mode, 4, {{0, {0, 0, 0, 1}}, {10, {0, 1, 0, 0}}}, 10),
                    AnimationTrack::ORIENTATION, s.walk);
            CHECK_THAT(refusal(*s.world),
                       Catch::Contains("ORIENTATION of Group 'wrap'") &&
                           Catch::Contains(mode == KS::LINEAR ? "normalised lerp" : "no interpolation"));
        }
    }
    SECTION("SLERP keys more than 180° apart") {
        AnimatedScene s;
        const glm::quat q = glm::angleAxis(glm::radians(200.0f), glm::vec3(0, 0, 1));
        s.track(*s.wrap, AnimatedScene::sequence(KS::SLERP, 4, {{0, {0, 0, 0, 1}}, {10, {q.x, q.y, q.z, q.w}}}, 10),
                AnimationTrack::ORIENTATION, s.walk);
        CHECK_THAT(refusal(*s.world), Catch::Contains("keyframe 1 is more than 180°"));
    }
    SECTION("two tracks of one controller on one property") {
        AnimatedScene s;
        s.track(*s.body, AnimatedScene::sequence(KS::STEP, 3, {{0, {0, 0, 0}}}, 1), AnimationTrack::TRANSLATION,
                s.walk);
        CHECK_THAT(refusal(*s.world), Catch::Contains("Group 'body'") && Catch::Contains("TRANSLATION twice"));
    }
    SECTION("a property other than translation, orientation and scale") {
        AnimatedScene s;
        auto material = std::make_shared<Material>();
        material->setName("paint");
        s.spinner->getAppearance(0)->setMaterial(material);
        s.track(*material, AnimatedScene::sequence(KS::LINEAR, 3, {{0, {1, 0, 0}}, {10, {0, 1, 0}}}, 10),
                AnimationTrack::DIFFUSE_COLOR, s.walk);
        CHECK_THAT(refusal(*s.world), Catch::Contains("Material 'paint'") && Catch::Contains("DIFFUSE_COLOR"));
        AnimatedScene t;
        t.track(*t.body, AnimatedScene::sequence(KS::STEP, 1, {{0, {0.5f}}}, 1), AnimationTrack::ALPHA, t.walk);
        CHECK_THAT(refusal(*t.world), Catch::Contains("Group 'body'") && Catch::Contains("ALPHA"));
    }
    SECTION("a node with a generic matrix, and the World") {
        AnimatedScene s;
        s.body->setTransform(glm::mat4(2.0f));
        CHECK_THAT(refusal(*s.world), Catch::Contains("Group 'body'") && Catch::Contains("generic matrix"));
        AnimatedScene t;
        t.world->setName("all");
        t.track(*t.world, AnimatedScene::sequence(KS::STEP, 3, {{0, {1, 0, 0}}}, 1), AnimationTrack::TRANSLATION,
                t.walk);
        CHECK_THAT(refusal(*t.world), Catch::Contains("World 'all'"));
    }
    SECTION("weights for another number of morph targets") {
        AnimatedScene s;
        s.blob->removeAnimationTrack(s.blob->getAnimationTrack(0).get()); // the engine keeps one size per mesh
        s.track(*s.blob, AnimatedScene::sequence(KS::STEP, 3, {{0, {1, 0, 0}}}, 1), AnimationTrack::MORPH_WEIGHTS,
                s.bounce);
        CHECK_THAT(refusal(*s.world),
                   Catch::Contains("MorphingMesh 'blob'") && Catch::Contains("3 components for 2 morph targets"));
    }
    SECTION("a morph target moving colours (glTF's targets are written with POSITION and NORMAL)") {
        AnimatedScene s;
        auto colors = [](float v) {
            auto a = std::make_shared<VertexArray>(3, 3, VertexArray::FLOAT);
            const float c[] = {v, v, v, v, v, v, v, v, v};
            a->set(0, 3, std::span<const float>(c));
            return a;
        };
        s.blob->getVertexBuffer()->setColors(colors(0.2f));
        for (int i = 0; i < s.blob->getMorphTargetCount(); ++i) s.blob->getMorphTarget(i)->setColors(colors(0.2f));
        REQUIRE_NOTHROW(exportGltf(*s.world, out("same-colours.gltf"))); // equal values: nothing moves
        s.blob->getMorphTarget(1)->setColors(colors(0.9f));
        CHECK_THAT(refusal(*s.world),
                   Catch::Contains("MorphingMesh 'blob': morph target 1 moves colours or texture coordinates"));
    }
    SECTION("a track without a controller does nothing and is not written") {
        AnimatedScene s;
        s.track(*s.wrap, AnimatedScene::sequence(KS::SPLINE, 3, {{0, {0, 0, 0}}}, 1), AnimationTrack::SCALE, nullptr);
        REQUIRE_NOTHROW(exportGltf(*s.world, out("no-controller.gltf")));
        CHECK(importGltf(out("no-controller.gltf")).animations.size() == 2);
    }
}
