// GltfExtras: glTF `extras` come back as the user object (GltfExtras, the JSON
// text) of the engine objects made from each glTF object — node → Group (and its
// camera/light children keep their own), mesh → Mesh, material → Appearance and
// Material, camera, light, animation → AnimationController, scene → World — and
// the names of those objects are kept. A file written here with a different JSON
// value of each kind (object, array, string, number, nested) per object.
#include "GltfTestFile.h"
#include "LoaderTestUtil.h"

#include <engine/Material.h>
#include <engine/World.h>

#include <any>

using namespace loaders_test;
using nlohmann::json;

namespace {

/// The object's extras as JSON, or null (with a failed check) when it has none.
json extrasOf(const tessera::Object3D& o) {
    const auto* e = std::any_cast<tessera::loaders::GltfExtras>(&o.getUserObject());
    if (!e) {
        FAIL_CHECK("no GltfExtras on '" << o.getName() << "'");
        return nullptr;
    }
    return json::parse(e->json);
}

tessera::Group* groupNamed(tessera::Group& g, const std::string& name) {
    if (g.getName() == name) return &g;
    for (const auto& c : g.children())
        if (auto* cg = dynamic_cast<tessera::Group*>(c.get()))
            if (auto* hit = groupNamed(*cg, name)) return hit;
    return nullptr;
}

} // namespace

TEST_CASE("GltfExtras: extras of nodes, meshes, materials, cameras, lights, animations and the scene are kept",
          "[loaders][gltf][extras]") {
    const json nodeExtras = {{"id", 17}, {"tags", {"a", "b"}}, {"nested", {{"x", 2.5}, {"on", true}}}};
    const json meshExtras = json::array({1, 2, nullptr, "three"});
    const json materialExtras = "shiny";
    const json cameraExtras = 42;
    const json lightExtras = {{"flicker", {{"hz", 3}}}};
    const json sceneExtras = {{"author", "test"}, {"version", 2}};
    const json animationExtras = {{"loop", false}};

    GltfTestFile f;
    f.doc["extensionsUsed"] = {"KHR_lights_punctual"};
    f.doc["scenes"] = {{{"name", "the scene"}, {"nodes", {0, 1, 2, 3}}, {"extras", sceneExtras}}};
    f.doc["nodes"] = {{{"name", "n"}, {"mesh", 0}, {"extras", nodeExtras}},
                      {{"name", "camera node"}, {"camera", 0}},
                      {{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}},
                      {{"name", "plain"}}};
    f.doc["cameras"] = {{{"name", "cam"}, {"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}}},
                         {"extras", cameraExtras}}};
    f.doc["extensions"]["KHR_lights_punctual"]["lights"] = {
        {{"name", "lamp"}, {"type", "point"}, {"extras", lightExtras}}};
    f.doc["materials"] = {{{"name", "paint"}, {"extras", materialExtras}}};
    const int pos = f.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
    f.doc["meshes"] = {
        {{"name", "tri"}, {"primitives", {{{"attributes", {{"POSITION", pos}}}, {"material", 0}}}}, {"extras", meshExtras}}};
    f.doc["animations"] = {{{"name", "spin"},
                            {"samplers", {{{"input", f.floats({0, 1}, "SCALAR")},
                                           {"output", f.floats({0, 0, 0, 1, 1, 1}, "VEC3")}}}},
                            {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}}}},
                            {"extras", animationExtras}}};

    auto scene = tessera::loaders::importGltf(f.write("extras.gltf"));
    for (const auto& w : scene.diagnostics.warnings) FAIL_CHECK("warning: " << w.jsonPath << ": " << w.message);

    CHECK(scene.world->getName() == "the scene");
    CHECK(extrasOf(*scene.world) == sceneExtras);

    tessera::Group* n = groupNamed(*scene.world, "n");
    REQUIRE(n);
    CHECK(extrasOf(*n) == nodeExtras);
    tessera::Group* plain = groupNamed(*scene.world, "plain");
    REQUIRE(plain);
    CHECK_FALSE(plain->getUserObject().has_value()); // no extras: nothing stored

    const Collected c = collect(*scene.world);
    REQUIRE(c.meshes.size() == 1);
    CHECK(c.meshes[0]->getName() == "tri");
    CHECK(extrasOf(*c.meshes[0]) == meshExtras);
    const auto& app = c.meshes[0]->getAppearance(0);
    CHECK(app->getName() == "paint");
    CHECK(extrasOf(*app) == materialExtras);
    REQUIRE(app->getMaterial());
    CHECK(app->getMaterial()->getName() == "paint");
    CHECK(extrasOf(*app->getMaterial()) == materialExtras);

    REQUIRE(!scene.cameras.empty());
    CHECK(extrasOf(*scene.cameras.front()) == cameraExtras);
    tessera::Light* lamp = nullptr;
    for (tessera::Light* l : c.lights)
        if (l->getMode() == tessera::Light::OMNI) lamp = l;
    REQUIRE(lamp);
    CHECK(lamp->getName() == "lamp"); // its node has no name
    CHECK(extrasOf(*lamp) == lightExtras);

    REQUIRE(scene.animations.size() == 1);
    CHECK(scene.animations[0].controller->getName() == "spin");
    CHECK(extrasOf(*scene.animations[0].controller) == animationExtras);
}
