// GltfRoundTrip: importGltf → exportGltf → importGltf gives the same scene, for
// plain glTF content (Khronos samples, one with morph targets, and tests/loaders/data): the same nodes
// (names, transforms), vertex and index data, materials, textures (pixels and
// filters), cameras and lights, and the same 128×128 picture pixel for pixel.
// Also written as .glb. Corpus files are skipped with a warning when absent.
#include "LoaderTestUtil.h"
#include "SceneCompare.h"

#include <loaders/GltfExporter.h>

#include <glm/common.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>

using namespace loaders_test;
using namespace tessera;
using namespace tessera::loaders;
namespace fs = std::filesystem;

namespace {

void roundTrip(const fs::path& source, const std::string& outName) {
    INFO("source " << source.string() << " → " << outName);
    auto first = importGltf(source);
    const fs::path out = outputFile("roundtrip/" + source.stem().string(), outName);
    exportGltf(*first.world, out, exportOptionsFor(first));
    auto second = importGltf(out);

    CHECK(first.defaultCamera == second.defaultCamera);
    CHECK(first.defaultLight == second.defaultLight);
    CHECK(first.cameras.size() == second.cameras.size());
    CHECK(activeCameraIndex(*first.world) == activeCameraIndex(*second.world));
    compareNodes(*first.world, *second.world, "");

    const auto a = render128(*first.world);
    const auto b = render128(*second.world);
    CHECK(differingPixels(*a, *b) == 0);
    // The picture is not empty: the comparison compared something.
    int drawn = 0;
    for (std::size_t i = 3; i < a->pixels().size(); i += 4) drawn += a->pixels()[i] != 0;
    CHECK(drawn > 0);
}

} // namespace

TEST_CASE("GltfRoundTrip: Khronos sample models, .gltf and .glb", "[loaders][gltf][export]") {
    for (const char* model : {"BoxTextured/glTF/BoxTextured.gltf", "BoxVertexColors/glTF/BoxVertexColors.gltf",
                              "Cameras/glTF/Cameras.gltf", "MultipleScenes/glTF/MultipleScenes.gltf",
                              "OrientationTest/glTF/OrientationTest.gltf",
                              "TextureSettingsTest/glTF/TextureSettingsTest.gltf",
                              "VertexColorTest/glTF/VertexColorTest.gltf",
                              "AlphaBlendModeTest/glTF/AlphaBlendModeTest.gltf",
                              "MorphPrimitivesTest/glTF/MorphPrimitivesTest.gltf"}) {
        const auto file = sample(model);
        if (file.empty()) continue;
        roundTrip(file, "out.gltf");
        roundTrip(file, "out.glb");
    }
}

TEST_CASE("GltfRoundTrip: the loader's test data", "[loaders][gltf][export]") {
    for (const char* name : {"triangle.gltf", "triangle.glb", "box_no_camera.gltf", "strip_fan.gltf"}) {
        roundTrip(data(name), "out.gltf");
        roundTrip(data(name), "out.glb");
    }
}

namespace {

/// A quad (two triangles) facing +Z: SHORT positions with scale 0.25 and bias, float
/// normals, texture coordinates, and (optionally) per-vertex RGBA colours.
Ref<Mesh> quad(Ref<Appearance> app, bool colors) {
    auto pos = std::make_shared<VertexArray>(4, 3, VertexArray::SHORT);
    const std::int16_t p[] = {-4, -4, 0, 4, -4, 0, 4, 4, 0, -4, 4, 0};
    pos->set(0, 4, std::span<const std::int16_t>(p));
    auto nrm = std::make_shared<VertexArray>(4, 3, VertexArray::FLOAT);
    const float n[] = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
    nrm->set(0, 4, std::span<const float>(n));
    auto tc = std::make_shared<VertexArray>(4, 2, VertexArray::FLOAT);
    const float t[] = {0, 1, 1, 1, 1, 0, 0, 0};
    tc->set(0, 4, std::span<const float>(t));
    auto vb = std::make_shared<VertexBuffer>();
    vb->setPositions(pos, 0.25f, glm::vec3(0.0f, 0.5f, 0.0f));
    vb->setNormals(nrm);
    vb->setTexCoords(0, tc);
    if (colors) {
        auto col = std::make_shared<VertexArray>(4, 4, VertexArray::FLOAT);
        const float c[] = {1, 0, 0, 1, 0, 0.7f, 0, 1, 0, 0, 0.3f, 1, 0.9f, 0.9f, 0.1f, 1};
        col->set(0, 4, std::span<const float>(c));
        vb->setColors(col);
    }
    auto ib = std::make_shared<IndexBuffer>(std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3});
    auto mesh = std::make_shared<Mesh>(vb, std::vector<Ref<IndexBuffer>>{ib}, std::vector<Ref<Appearance>>{app});
    mesh->setName("quad");
    return mesh;
}

/// An Appearance as the default mapping builds it from (base, metallic, roughness,
/// emissive), with GLTF-MAPPING.md §1's formulas written out.
Ref<Appearance> pbrAppearance(glm::vec4 base, float metallic, float roughness, glm::vec3 emissive, bool tracking) {
    auto mat = std::make_shared<Material>();
    mat->setColor(Material::DIFFUSE, base);
    mat->setColor(Material::AMBIENT, glm::vec4(glm::vec3(base), 1.0f));
    mat->setColor(Material::EMISSIVE, glm::vec4(emissive, 1.0f));
    const glm::vec3 spec = glm::mix(glm::vec3(0.04f), glm::vec3(base), metallic) * (1.0f - roughness);
    mat->setColor(Material::SPECULAR, glm::vec4(spec, 1.0f));
    const float a = roughness * roughness;
    mat->setShininess(std::clamp(2.0f / (a * a) - 2.0f, 0.0f, 128.0f));
    mat->setVertexColorTrackingEnable(tracking);
    auto app = std::make_shared<Appearance>();
    app->setMaterial(mat);
    app->setCompositingMode(std::make_shared<CompositingMode>());
    app->setPolygonMode(std::make_shared<PolygonMode>());
    return app;
}

} // namespace

TEST_CASE("GltfRoundTrip: an engine-built scene through the default mapping", "[loaders][gltf][export]") {
    // Built in the importer's shape (a Group per glTF node, content as its first
    // children) so that the re-imported world must equal it node for node.
    auto world = std::make_shared<World>();
    world->setBackground(std::make_shared<Background>());

    // Lit, with vertex colour tracking under a non-white base colour: the exporter
    // must divide COLOR_0 by baseColorFactor for the importer's product to match.
    auto lit = pbrAppearance({0.5f, 0.8f, 0.25f, 1.0f}, 0.3f, 0.6f, glm::vec3(0.0f), true);
    lit->setName("lit");
    auto a = std::make_shared<Group>();
    a->setName("a");
    a->setTranslation({-1.0f, 0.0f, 0.0f});
    a->addChild(quad(lit, true));
    world->addChild(a);

    // Textured (offset and scale: KHR_texture_transform), alpha-tested, emission
    // above 1 (KHR_materials_emissive_strength), shininess clamped at 128.
    auto textured = pbrAppearance({1.0f, 1.0f, 1.0f, 1.0f}, 0.0f, 0.1f, {2.0f, 1.0f, 0.5f}, false);
    textured->setName("textured");
    textured->getCompositingMode()->setAlphaThreshold(0.5f);
    std::vector<std::uint8_t> px = {255, 0, 0, 255, 0, 255, 0, 100, 0, 0, 255, 255, 255, 255, 255, 255};
    auto tex = std::make_shared<Texture2D>(std::make_shared<Image2D>(Image2D::RGBA, 2, 2, px));
    tex->setBlending(Texture::FUNC_MODULATE);
    tex->setCoordinateSet(0);
    tex->setMinMagFilter(Texture::FILTER_NEAREST, Texture::FILTER_NEAREST);
    tex->setWrapping(Texture::WRAP_CLAMP, Texture::WRAP_REPEAT);
    tex->setTranslation({0.25f, 0.5f, 0.0f});
    tex->setScale({2.0f, 2.0f, 1.0f});
    textured->setTexture(0, tex);
    auto b = std::make_shared<Group>();
    b->setName("b");
    b->setTranslation({1.0f, 0.0f, 0.0f});
    b->addChild(quad(textured, false));
    world->addChild(b);

    // Unlit (no Material) under a mirroring node: the importer's default colour,
    // and its clockwise winding.
    auto unlit = std::make_shared<Appearance>();
    unlit->setName("unlit");
    unlit->setCompositingMode(std::make_shared<CompositingMode>());
    auto pm = std::make_shared<PolygonMode>();
    pm->setWinding(PolygonMode::WINDING_CW);
    pm->setCulling(PolygonMode::CULL_NONE);
    pm->setTwoSidedLightingEnable(true);
    unlit->setPolygonMode(pm);
    auto c = std::make_shared<Group>();
    c->setName("c");
    c->setTranslation({0.0f, -1.5f, 0.0f});
    c->setScale({-1.0f, 0.5f, 1.0f});
    auto unlitQuad = quad(unlit, false);
    unlitQuad->getVertexBuffer()->setDefaultColor({0.2f, 0.4f, 0.6f, 1.0f});
    c->addChild(unlitQuad);
    world->addChild(c);

    auto camGroup = std::make_shared<Group>();
    camGroup->setName("cam");
    camGroup->setTranslation({0.0f, 0.0f, 6.0f});
    auto camera = std::make_shared<Camera>();
    camera->setName("cam");
    camera->setPerspective(50.0f, 0.0f, 0.1f, 100.0f);
    camGroup->addChild(camera);
    world->addChild(camGroup);
    world->setActiveCamera(camera.get());

    auto sunGroup = std::make_shared<Group>();
    sunGroup->setName("sun");
    sunGroup->setOrientation(-30.0f, {1.0f, 0.0f, 0.0f});
    auto sun = std::make_shared<Light>();
    sun->setName("sun");
    sun->setColor({1.0f, 0.9f, 0.8f});
    sun->setIntensity(0.9f);
    sunGroup->addChild(sun);
    world->addChild(sunGroup);

    // The importer's implicit ambient, last: not written, re-added by the import.
    auto ambient = std::make_shared<Light>();
    ambient->setMode(Light::AMBIENT);
    ambient->setColor(glm::vec3(0.2f));
    ambient->setName("ambient");
    world->addChild(ambient);

    const fs::path file = outputFile("roundtrip/engine-built", "scene.gltf");
    ExportOptions options;
    options.omit = {ambient.get()};
    exportGltf(*world, file, options);
    auto back = importGltf(file);
    CHECK_FALSE(back.defaultCamera);
    CHECK_FALSE(back.defaultLight);
    compareNodes(*world, *back.world, "");
    CHECK(differingPixels(*render128(*world), *render128(*back.world)) == 0);

    // The mirrored node's material says the winding before the importer's flip.
    std::ifstream in(file);
    const auto doc = nlohmann::json::parse(in);
    bool sawUnlit = false;
    for (const auto& m : doc["materials"])
        if (m.value("name", "") == "unlit") {
            sawUnlit = true;
            CHECK(m["extensions"]["TESSERA_m3g"]["polygonMode"]["winding"] == "CCW");
            CHECK(m["extensions"].count("KHR_materials_unlit") == 1);
        }
    CHECK(sawUnlit);
}
