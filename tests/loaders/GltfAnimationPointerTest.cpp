// GltfAnimationPointer: KHR_animation_pointer channels onto the engine's track
// properties, and ImportResult::apply() being pure. A file written here animates
// through pointers a node's translation and rotation, a material's base colour
// and emission (the material is used under a mirrored node too, so two Materials
// come from it), a spot light's colour, intensity and cone, a camera's field of
// view (CUBICSPLINE), near and far planes, a node's KHR_node_visibility and a
// node's morph weights; every value expected is computed here from the glTF
// formulas and GLTF-MAPPING.md §1. Then malformed pointers, unsupported ones, and
// the Khronos validator's KHR_animation_pointer files.
#include "GltfTestFile.h"
#include "LoaderTestUtil.h"

#include <engine/Material.h>
#include <engine/MorphingMesh.h>
#include <engine/World.h>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <map>

using namespace loaders_test;
using tessera::Material;

namespace {

const float PI = 3.14159265358979f;
const float DEG = 180.0f / PI;

tessera::Node* named(tessera::Node& n, const std::string& name) {
    if (n.getName() == name) return &n;
    if (auto* g = dynamic_cast<tessera::Group*>(&n))
        for (const auto& c : g->children())
            if (auto* hit = named(*c, name)) return hit;
    return nullptr;
}

void requireNear(const glm::vec4& a, const glm::vec4& b, float eps = 1e-5f) {
    INFO("(" << a.x << ", " << a.y << ", " << a.z << ", " << a.w << ") vs (" << b.x << ", " << b.y << ", " << b.z
             << ", " << b.w << ")");
    REQUIRE(glm::length(a - b) < eps);
}
void requireNear(const glm::vec3& a, const glm::vec3& b, float eps = 1e-5f) {
    requireNear(glm::vec4(a, 0.0f), glm::vec4(b, 0.0f), eps);
}

nlohmann::json pointerChannel(int sampler, const std::string& pointer) {
    return {{"sampler", sampler},
            {"target", {{"path", "pointer"}, {"extensions", {{"KHR_animation_pointer", {{"pointer", pointer}}}}}}}};
}

/// Nodes: 0 "a" (mesh 0), 1 "cam" (camera 0), 2 "spot" (light 0), 3 "mirror"
/// (mesh 0, scale −1 in x: a second Appearance and Material for material 0),
/// 4 "vis", 5 "morph" (mesh 1, two targets). Material 0: metallic 0.5, roughness
/// 0.5, emissive strength 2. Animation 0 "pointers", keys at 0 and 1 s; animation
/// 1 "other": node 0's scale (a plain channel) and the light's intensity.
GltfTestFile pointerFile() {
    GltfTestFile f;
    f.doc["extensionsUsed"] = {"KHR_animation_pointer", "KHR_lights_punctual", "KHR_materials_emissive_strength"};
    f.doc["nodes"] = {{{"name", "a"}, {"mesh", 0}, {"translation", {5, 5, 5}}},
                      {{"name", "cam"}, {"camera", 0}},
                      {{"name", "spot"}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}},
                      {{"name", "mirror"}, {"mesh", 0}, {"scale", {-1, 1, 1}}},
                      {{"name", "vis"}},
                      {{"name", "morph"}, {"mesh", 1}}};
    f.doc["scenes"] = {{{"nodes", {0, 1, 2, 3, 4, 5}}}};
    f.doc["cameras"] = {{{"type", "perspective"},
                         {"perspective", {{"yfov", 0.5}, {"znear", 0.1}, {"zfar", 100}, {"aspectRatio", 1.0}}}}};
    f.doc["extensions"]["KHR_lights_punctual"]["lights"] = {
        {{"type", "spot"}, {"color", {1, 1, 1}}, {"intensity", 1}, {"spot", {{"outerConeAngle", 0.2}}}}};
    f.doc["materials"] = {{{"name", "mat"},
                           {"pbrMetallicRoughness",
                            {{"baseColorFactor", {1, 1, 1, 1}}, {"metallicFactor", 0.5}, {"roughnessFactor", 0.5}}},
                           {"emissiveFactor", {0, 0, 0}},
                           {"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", 2}}}}}}};
    const int pos = f.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
    const int d0 = f.floats({1, 0, 0, 0, 0, 0, 0, 0, 0}, "VEC3"), d1 = f.floats({0, 1, 0, 0, 0, 0, 0, 0, 0}, "VEC3");
    f.doc["meshes"] = {{{"primitives", {{{"attributes", {{"POSITION", pos}}}, {"material", 0}}}}},
                       {{"primitives", {{{"attributes", {{"POSITION", pos}}},
                                         {"material", 0},
                                         {"targets", {{{"POSITION", d0}}, {{"POSITION", d1}}}}}}}}};
    const int t01 = f.floats({0, 1}, "SCALAR");
    const float h = std::sin(PI / 4);
    const std::vector<std::pair<std::string, int>> channels = {
        {"/nodes/0/translation", f.floats({0, 0, 0, 2, 4, 6}, "VEC3")},
        {"/nodes/0/rotation", f.floats({0, 0, 0, 1, 0, 0, h, h}, "VEC4")},
        {"/materials/0/pbrMetallicRoughness/baseColorFactor", f.floats({1, 0, 0, 1, 0, 0, 1, 0.5f}, "VEC4")},
        {"/materials/0/emissiveFactor", f.floats({0, 0, 0, 1, 0.5f, 0}, "VEC3")},
        {"/extensions/KHR_lights_punctual/lights/0/color", f.floats({1, 1, 1, 0, 1, 0}, "VEC3")},
        {"/extensions/KHR_lights_punctual/lights/0/intensity", f.floats({1, 5}, "SCALAR")},
        {"/extensions/KHR_lights_punctual/lights/0/spot/outerConeAngle", f.floats({0.2f, 0.6f}, "SCALAR")},
        {"/cameras/0/perspective/znear", f.floats({0.1f, 0.5f}, "SCALAR")},
        {"/cameras/0/perspective/zfar", f.floats({100, 200}, "SCALAR")},
        {"/nodes/5/weights", f.floats({0, 0, 1, 0.5f}, "SCALAR")},
    };
    nlohmann::json samplers = nlohmann::json::array(), chans = nlohmann::json::array();
    for (const auto& [pointer, output] : channels) {
        chans.push_back(pointerChannel(int(samplers.size()), pointer));
        samplers.push_back({{"input", t01}, {"output", output}});
    }
    // yfov CUBICSPLINE: (in-tangent, value, out-tangent) per key, tangents in rad/s.
    chans.push_back(pointerChannel(int(samplers.size()), "/cameras/0/perspective/yfov"));
    samplers.push_back({{"input", t01},
                        {"output", f.floats({9, 0.5f, 1.0f, 0, 1.0f, 9}, "SCALAR")},
                        {"interpolation", "CUBICSPLINE"}});
    // KHR_node_visibility's bool: UNSIGNED_BYTE, STEP.
    chans.push_back(pointerChannel(int(samplers.size()), "/nodes/4/extensions/KHR_node_visibility/visible"));
    samplers.push_back({{"input", t01}, {"output", f.unsignedInts({1, 0}, "SCALAR", 8)}, {"interpolation", "STEP"}});
    nlohmann::json other = {
        {"name", "other"},
        {"samplers",
         {{{"input", t01}, {"output", f.floats({2, 2, 2, 4, 4, 4}, "VEC3")}},
          {{"input", t01}, {"output", f.floats({3, 3}, "SCALAR")}}}},
        {"channels",
         {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "scale"}}}},
          pointerChannel(1, "/extensions/KHR_lights_punctual/lights/0/intensity")}}};
    f.doc["animations"] = {{{"name", "pointers"}, {"samplers", samplers}, {"channels", chans}}, other};
    return f;
}

std::vector<Material*> materialsOf(tessera::World& w) {
    std::vector<Material*> out;
    for (tessera::Mesh* m : collect(w).meshes)
        if (Material* mat = m->getAppearance(0)->getMaterial().get())
            if (std::find(out.begin(), out.end(), mat) == out.end()) out.push_back(mat);
    return out;
}

/// Everything the file's animations can touch, as numbers, for comparing two worlds.
std::vector<float> pose(tessera::World& w) {
    std::vector<float> v;
    auto push = [&](auto x) {
        for (int i = 0; i < x.length(); ++i) v.push_back(x[i]);
    };
    auto& a = *named(w, "a");
    auto& t = dynamic_cast<tessera::Transformable&>(a);
    push(t.getTranslation());
    push(t.getScale());
    push(glm::vec4(t.getOrientationQuat().x, t.getOrientationQuat().y, t.getOrientationQuat().z,
                   t.getOrientationQuat().w));
    for (Material* m : materialsOf(w))
        for (auto target : {Material::DIFFUSE, Material::AMBIENT, Material::EMISSIVE, Material::SPECULAR})
            push(m->getColor(target));
    const Collected c = collect(w);
    for (tessera::Light* l : c.lights) {
        push(l->getColor());
        v.push_back(l->getIntensity());
        v.push_back(l->getSpotAngle());
    }
    for (tessera::Camera* cam : c.cameras) {
        v.push_back(cam->getFovy());
        v.push_back(cam->getNear());
        v.push_back(cam->getFar());
    }
    v.push_back(named(w, "vis")->isRenderingEnabled() ? 1.0f : 0.0f);
    for (tessera::Mesh* m : c.meshes)
        if (auto* mm = dynamic_cast<tessera::MorphingMesh*>(m))
            for (float x : mm->getWeights()) v.push_back(x);
    return v;
}

/// glTF 2.0 Appendix C for one component: Δ = t₁ − t₀, s = (t − t₀)/Δ.
float gltfCubic(float s, float delta, float v0, float b0, float v1, float a1) {
    const float s2 = s * s, s3 = s2 * s;
    return (2 * s3 - 3 * s2 + 1) * v0 + (s3 - 2 * s2 + s) * delta * b0 + (-2 * s3 + 3 * s2) * v1 +
           (s3 - s2) * delta * a1;
}

} // namespace

TEST_CASE("GltfAnimationPointer: each pointer drives its M3G property with the mapping's values",
          "[loaders][gltf][animation][pointer]") {
    auto scene = tessera::loaders::importGltf(pointerFile().write("pointer.gltf"));
    for (const auto& w : scene.diagnostics.warnings) FAIL_CHECK("warning: " << w.jsonPath << ": " << w.message);
    REQUIRE(scene.animations.size() == 2);
    const auto materials = materialsOf(*scene.world);
    REQUIRE(materials.size() == 2); // material 0 plain and under the mirrored node
    const Collected c = collect(*scene.world);
    tessera::Light* spot = nullptr;
    for (tessera::Light* l : c.lights)
        if (l->getMode() == tessera::Light::SPOT) spot = l;
    REQUIRE(spot);
    tessera::Camera* cam = c.cameras.front();
    auto& a = dynamic_cast<tessera::Transformable&>(*named(*scene.world, "a"));
    tessera::Node& vis = *named(*scene.world, "vis");
    tessera::MorphingMesh* morph = nullptr;
    for (tessera::Mesh* m : c.meshes)
        if (auto* mm = dynamic_cast<tessera::MorphingMesh*>(m)) morph = mm;
    REQUIRE(morph);

    scene.apply(0, 0.25f); // a quarter of the way from key 0 to key 1
    requireNear(a.getTranslation(), {0.5f, 1.0f, 1.5f});
    const glm::quat q = a.getOrientationQuat(); // SLERP: 22.5° of the 90° about z
    CHECK(std::fabs(glm::dot(q, glm::angleAxis(PI / 8, glm::vec3(0, 0, 1)))) == Approx(1.0f).epsilon(1e-5));
    // baseColorFactor (1,0,0,1) → (0,0,1,0.5): (0.75, 0, 0.25, 0.875). GLTF-MAPPING.md §1:
    // diffuse = it, ambient = its rgb, specular = mix(0.04, rgb, 0.5)·(1 − 0.5) = 0.01 + 0.25·rgb.
    for (Material* m : materials) {
        requireNear(m->getColor(Material::DIFFUSE), {0.75f, 0.0f, 0.25f, 0.875f});
        requireNear(m->getColor(Material::AMBIENT), {0.75f, 0.0f, 0.25f, 1.0f});
        requireNear(m->getColor(Material::SPECULAR), {0.01f + 0.1875f, 0.01f, 0.01f + 0.0625f, 1.0f});
        // emissiveFactor (0.25, 0.125, 0) × emissiveStrength 2.
        requireNear(m->getColor(Material::EMISSIVE), {0.5f, 0.25f, 0.0f, 1.0f});
    }
    requireNear(spot->getColor(), {0.75f, 1.0f, 0.75f});
    CHECK(spot->getIntensity() == Approx(2.0f));
    CHECK(spot->getSpotAngle() == Approx(0.3f * DEG).epsilon(1e-5)); // radians → degrees
    CHECK(cam->getFovy() == Approx(gltfCubic(0.25f, 1.0f, 0.5f, 1.0f, 1.0f, 0.0f) * DEG).epsilon(1e-5));
    CHECK(cam->getNear() == Approx(0.2f).epsilon(1e-5));
    CHECK(cam->getFar() == Approx(125.0f).epsilon(1e-5));
    CHECK(vis.isRenderingEnabled()); // STEP: key 0 (1) until 1 s
    REQUIRE(morph->getWeights().size() == 2);
    CHECK(morph->getWeights()[0] == Approx(0.25f));
    CHECK(morph->getWeights()[1] == Approx(0.125f));

    scene.apply(0, 1.0f);
    CHECK_FALSE(vis.isRenderingEnabled()); // key 1: 0 is false
    CHECK(cam->getFovy() == Approx(1.0f * DEG).epsilon(1e-5));
    requireNear(materials[0]->getColor(Material::DIFFUSE), {0.0f, 0.0f, 1.0f, 0.5f});
}

TEST_CASE("GltfAnimationPointer: apply() gives the same pose whatever was applied before",
          "[loaders][gltf][animation][pointer][apply]") {
    const auto path = pointerFile().write("pointer_pure.gltf");
    for (float t : {0.25f, 0.6f, 1.0f}) {
        INFO("t = " << t);
        auto fresh0 = tessera::loaders::importGltf(path);
        fresh0.apply(0, t);
        auto fresh1 = tessera::loaders::importGltf(path);
        fresh1.apply(1, t);

        auto scene = tessera::loaders::importGltf(path);
        const std::vector<float> stored = pose(*scene.world);
        scene.apply(1, t); // scale (2..4) and intensity 3, which animation 0 leaves alone
        scene.apply(0, t);
        CHECK(pose(*scene.world) == pose(*fresh0.world));
        // Animation 1's scale is back to the stored (1, 1, 1), not left at its value.
        requireNear(dynamic_cast<tessera::Transformable&>(*named(*scene.world, "a")).getScale(), {1, 1, 1});
        scene.apply(1, t);
        CHECK(pose(*scene.world) == pose(*fresh1.world));
        // Even a property changed by hand comes back when an animation drives it somewhere.
        dynamic_cast<tessera::Transformable&>(*named(*scene.world, "a")).setTranslation({9, 9, 9});
        scene.apply(1, t);
        CHECK(pose(*scene.world) == pose(*fresh1.world));
        CHECK(pose(*fresh1.world) != stored); // the comparison can tell poses apart
    }
}

TEST_CASE("GltfAnimationPointer: bad pointers are refused with their JSON path",
          "[loaders][gltf][animation][pointer][errors]") {
    const std::string c0 = "/animations/0/channels/0/target";
    const std::string p0 = c0 + "/extensions/KHR_animation_pointer/pointer";
    auto withPointer = [](const std::string& pointer) {
        GltfTestFile f = pointerFile();
        f.doc["animations"][0]["channels"][0]["target"]["extensions"]["KHR_animation_pointer"]["pointer"] = pointer;
        return f;
    };
    requireImportError(withPointer("nodes/0/translation").write("ptr_syntax.gltf"), p0,
                       "'nodes/0/translation' is not a JSON pointer (RFC 6901: '/' before each token, '~' only in "
                       "~0 and ~1)");
    requireImportError(withPointer("/nodes/0/transl~2ation").write("ptr_tilde.gltf"), p0,
                       "'/nodes/0/transl~2ation' is not a JSON pointer (RFC 6901: '/' before each token, '~' only "
                       "in ~0 and ~1)");
    requireImportError(withPointer("/nodes/9/translation").write("ptr_range.gltf"), p0,
                       "'/nodes/9/translation': node 9 does not exist (the file has 6)");
    requireImportError(withPointer("/nodes/01/translation").write("ptr_index.gltf"), p0,
                       "'/nodes/01/translation': '01' is not a node index");
    requireImportError(withPointer("/extensions/KHR_lights_punctual/lights/1/color").write("ptr_light.gltf"), p0,
                       "'/extensions/KHR_lights_punctual/lights/1/color': light 1 does not exist (the file has 1)");
    requireImportError(withPointer("/nodes/0/weights").write("ptr_weights.gltf"), p0,
                       "'/nodes/0/weights' is not defined in the asset: node 0 has no morph targets");
    {
        GltfTestFile f = pointerFile(); // channel 8 is zfar
        f.doc["cameras"][0]["perspective"].erase("zfar");
        requireImportError(f.write("ptr_zfar.gltf"), "/animations/0/channels/8/target/extensions/KHR_animation_pointer/pointer",
                           "'/cameras/0/perspective/zfar' is not defined in the asset: camera 0 has no zfar (an "
                           "infinite projection)");
    }
    {
        // The translation pointer's output (VEC3, accessor 4) on a VEC4 property.
        GltfTestFile f = withPointer("/materials/0/pbrMetallicRoughness/baseColorFactor");
        requireImportError(f.write("ptr_type.gltf"), "/animations/0/samplers/0/output",
                           "accessor 4 is VEC3 of componentType 5126, pointer "
                           "'/materials/0/pbrMetallicRoughness/baseColorFactor' needs VEC4 of a float or integer "
                           "componentType");
    }
    {
        GltfTestFile f = pointerFile(); // the visibility bool (sampler 11) made LINEAR
        f.doc["animations"][0]["samplers"][11]["interpolation"] = "LINEAR";
        requireImportError(f.write("ptr_bool.gltf"), "/animations/0/samplers/11/interpolation",
                           "pointer '/nodes/4/extensions/KHR_node_visibility/visible' animates a bool, which needs "
                           "STEP, not LINEAR");
    }
    {
        GltfTestFile f = pointerFile();
        f.doc["animations"][0]["channels"][0]["target"]["node"] = 0;
        requireImportError(f.write("ptr_node.gltf"), c0 + "/node",
                           "must not be set when path is \"pointer\" (KHR_animation_pointer)");
    }
    {
        GltfTestFile f = pointerFile();
        // Without the extension object, "pointer" is a path glTF does not define:
        // a warning (the validator's VALUE_NOT_IN_LIST), and the channel is ignored.
        f.doc["animations"][0]["channels"][0]["target"].erase("extensions");
        const auto scene = tessera::loaders::importGltf(f.write("ptr_noext.gltf"));
        bool warned = false;
        for (const auto& d : scene.diagnostics.warnings) warned = warned || d.jsonPath == c0 + "/path";
        CHECK(warned);
    }
}

TEST_CASE("GltfAnimationPointer: other pointers and repeated properties are warned about once",
          "[loaders][gltf][animation][pointer]") {
    GltfTestFile f = pointerFile();
    auto& chans = f.doc["animations"][0]["channels"];
    chans[3]["target"]["extensions"]["KHR_animation_pointer"]["pointer"] = "/materials/0/pbrMetallicRoughness/roughnessFactor";
    chans[3]["sampler"] = 5; // a SCALAR output
    // A plain channel for node 0's translation, which channel 0 already animates.
    chans.push_back({{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}});
    auto scene = tessera::loaders::importGltf(f.write("pointer_warn.gltf"));
    REQUIRE(scene.diagnostics.warnings.size() == 2);
    // Plain channels are taken first: pointer channel 0 is the repeat.
    CHECK(scene.diagnostics.warnings[0].jsonPath == "/animations/0/channels/0");
    CHECK(scene.diagnostics.warnings[0].message ==
          "a second channel for node 0 translation in the same animation; ignored");
    CHECK(scene.diagnostics.warnings[1].jsonPath ==
          "/animations/0/channels/3/target/extensions/KHR_animation_pointer/pointer");
    CHECK(scene.diagnostics.warnings[1].message ==
          "animation pointer '/materials/0/pbrMetallicRoughness/roughnessFactor' is not a property the loader "
          "animates; ignored");
    scene.apply(0, 0.25f);
    requireNear(dynamic_cast<tessera::Transformable&>(*named(*scene.world, "a")).getTranslation(), {0.5f, 1.0f, 1.5f});
}

TEST_CASE("GltfAnimationPointer: the validator's KHR_animation_pointer files are refused or imported, never crash",
          "[loaders][gltf][animation][pointer][corpus]") {
    const auto dir = corpus() / "khronos-validator-tests/ext/KHR_animation_pointer/data/animation/channel/target";
    if (!std::filesystem::exists(dir)) {
        WARN("SKIPPED: corpus folder not found: " << dir.string());
        return;
    }
    // Refused for the pointer: what the validator reports as errors that leave
    // nothing to animate.
    const std::map<std::string, std::string> refused = {
        {"invalid_channel_target_node.gltf", "/animations/0/channels/0/target/node"},
        {"invalid_pointer_syntax.gltf", "/animations/0/channels/0/target/extensions/KHR_animation_pointer/pointer"},
        {"missing_pointer.gltf", "/animations/0/channels/0/target/extensions/KHR_animation_pointer/pointer"},
        // A plain path with the extension object: the validator's error, so refused.
        {"invalid_channel_target_path.gltf", "/animations/0/channels/0/target/extensions/KHR_animation_pointer"},
    };
    // Imported with a warning at this path: the others have sampler inputs without a
    // bufferView (all zeros: no keys, so the channel is ignored), or a "pointer"
    // path without the extension on its target (a path glTF does not define: the
    // validator warns; unexpected_extension has the object on the channel instead).
    const std::string input = "/animations/0/samplers/0/input";
    const std::map<std::string, std::string> warned = {
        {"valid.gltf", input},
        {"custom_property.gltf", input},
        {"missing_extension_declaration.gltf", "/animations/0/channels/0/target/path"},
        {"unexpected_extension.gltf", "/animations/0/channels/0/target/path"},
    };
    int files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        if (entry.path().extension() != ".gltf") continue;
        const std::string name = entry.path().filename().string();
        INFO(name);
        ++files;
        if (const auto w = warned.find(name); w != warned.end()) {
            const auto r = tessera::loaders::importGltf(entry.path()); // any exception fails the test
            bool found = false;
            for (const auto& d : r.diagnostics.warnings) found = found || d.jsonPath == w->second;
            CHECK(found);
            continue;
        }
        const auto it = refused.find(name);
        REQUIRE(it != refused.end());
        try {
            tessera::loaders::importGltf(entry.path()); // any other exception fails the test
            FAIL("no ImportError");
        } catch (const tessera::loaders::ImportError& e) {
            CHECK(e.jsonPath() == it->second);
        }
    }
    CHECK(files == 8);
}
