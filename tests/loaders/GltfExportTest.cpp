// GltfExport: what exportGltf() writes for engine-built scenes, read back as
// JSON and binary and checked against GLTF-MAPPING.md and glTF 2.0 by hand-
// computed values: vertex data with M3G's scale and bias applied, node TRS and
// matrices, the TESSERA_m3g blocks (material, node, light, scene), cameras and
// lights, the .glb layout, refusals naming the object, and the Khronos validator
// (run when node and the validator are installed, skipped with a warning if not).
#include "AnimatedScene.h"
#include "LoaderTestUtil.h"

#include <loaders/GltfExporter.h>

#include <engine/Sprite3D.h>

#include <glm/gtc/type_ptr.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>

using namespace loaders_test;
using namespace tessera;
using namespace tessera::loaders;
namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

fs::path out(const std::string& name) { return outputFile("export", name); }

std::vector<std::uint8_t> bytesOf(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

json jsonOf(const fs::path& p) {
    std::ifstream in(p);
    return json::parse(in);
}

/// The float values of accessor `index` of a .gltf written with its .bin beside it.
std::vector<float> floatsOf(const json& doc, const fs::path& gltf, int index) {
    const json& a = doc["accessors"][std::size_t(index)];
    REQUIRE(a["componentType"] == 5126);
    const json& v = doc["bufferViews"][a["bufferView"].get<std::size_t>()];
    const auto bin = bytesOf(gltf.parent_path() / doc["buffers"][0]["uri"].get<std::string>());
    const std::size_t offset = v["byteOffset"].get<std::size_t>() + a.value("byteOffset", std::size_t(0));
    const std::size_t n = v["byteLength"].get<std::size_t>() / 4;
    std::vector<float> values(n);
    std::memcpy(values.data(), bin.data() + offset, n * 4);
    return values;
}

Ref<Mesh> triangleMesh(Ref<Appearance> app) {
    auto pos = std::make_shared<VertexArray>(3, 3, VertexArray::SHORT);
    const std::int16_t p[] = {0, 0, 0, 2, 0, 0, 0, 4, 0};
    pos->set(0, 3, std::span<const std::int16_t>(p));
    auto tc = std::make_shared<VertexArray>(3, 2, VertexArray::SHORT);
    const std::int16_t t[] = {0, 0, 10, 0, 0, 10};
    tc->set(0, 3, std::span<const std::int16_t>(t));
    auto nrm = std::make_shared<VertexArray>(3, 3, VertexArray::FLOAT);
    const float n[] = {0, 0, 1, 0, 0, 1, 0, 0, 1};
    nrm->set(0, 3, std::span<const float>(n));
    auto vb = std::make_shared<VertexBuffer>();
    vb->setPositions(pos, 0.5f, glm::vec3(1.0f, 2.0f, 3.0f));
    vb->setTexCoords(0, tc, 0.1f, glm::vec3(0.5f, 0.25f, 0.0f));
    vb->setNormals(nrm);
    auto ib = std::make_shared<IndexBuffer>(std::vector<std::uint32_t>{0, 1, 2});
    auto mesh = std::make_shared<Mesh>(vb, std::vector<Ref<IndexBuffer>>{ib}, std::vector<Ref<Appearance>>{app});
    mesh->setName("tri");
    return mesh;
}

Ref<Image2D> checker() {
    std::vector<std::uint8_t> px(4 * 4 * 3);
    for (int i = 0; i < 16; ++i)
        for (int c = 0; c < 3; ++c) px[std::size_t(i * 3 + c)] = std::uint8_t(((i + i / 4) % 2) ? 255 : 10 * c);
    return std::make_shared<Image2D>(Image2D::RGB, 4, 4, std::move(px));
}

/// A scene using most of what the exporter writes: every test below looks at part of it.
struct RichScene {
    Ref<World> world = std::make_shared<World>();
    Ref<Group> group = std::make_shared<Group>();
    Ref<Group> matrixGroup = std::make_shared<Group>();
    Ref<Camera> perspective = std::make_shared<Camera>();
    Ref<Camera> parallel = std::make_shared<Camera>();
    Ref<Light> ambient = std::make_shared<Light>();
    Ref<Light> spot = std::make_shared<Light>();
    Ref<Appearance> app = std::make_shared<Appearance>();

    RichScene() {
        auto mat = std::make_shared<Material>();
        mat->setColor(Material::AMBIENT, {0.1f, 0.2f, 0.3f, 1.0f});
        mat->setColor(Material::DIFFUSE, {0.4f, 0.5f, 0.6f, 0.7f});
        mat->setColor(Material::EMISSIVE, {0.05f, 0.0f, 0.0f, 1.0f});
        mat->setColor(Material::SPECULAR, {0.9f, 0.8f, 0.7f, 1.0f});
        mat->setShininess(20.0f);
        app->setMaterial(mat);
        app->setLayer(3);
        app->setName("rich");
        auto pm = std::make_shared<PolygonMode>();
        pm->setCulling(PolygonMode::CULL_FRONT);
        pm->setShading(PolygonMode::SHADE_FLAT);
        pm->setWinding(PolygonMode::WINDING_CW);
        pm->setLocalCameraLightingEnable(true);
        app->setPolygonMode(pm);
        auto cm = std::make_shared<CompositingMode>();
        auto blender = std::make_shared<Blender>();
        blender->setBlending(Blender::SRC_ALPHA, Blender::ONE, Blender::ONE_MINUS_CONSTANT_COLOR, Blender::ZERO);
        blender->setBlendEquation(Blender::FUNC_SUBTRACT, Blender::MAX);
        blender->setBlendColor({0.25f, 0.5f, 0.75f, 1.0f});
        cm->setBlender(blender);
        auto stencil = std::make_shared<Stencil>();
        stencil->setStencilFunc(Stencil::FRONT, Stencil::EQUAL, 3, 0x0F);
        stencil->setStencilOps(Stencil::FRONT, Stencil::ZERO, Stencil::INCR_WRAP, Stencil::INVERT);
        stencil->setStencilWriteMask(Stencil::BACK, 0xF0);
        cm->setStencil(stencil);
        cm->setLogicOp(CompositingMode::LOGIC_XOR);
        cm->setAlphaThreshold(0.25f);
        cm->setDepthFunc(CompositingMode::GREATER);
        cm->setDepthWriteEnable(false);
        cm->setDepthOffset(-1.0f, -2.0f);
        cm->setAlphaWriteEnable(false);
        cm->setScissor(true, 1, 2, 30, 40);
        app->setCompositingMode(cm);
        auto tex = std::make_shared<Texture2D>(checker());
        tex->setMinMagFilter(Texture::FILTER_NEAREST_MIPMAP_LINEAR, Texture::FILTER_NEAREST);
        tex->setWrapping(Texture::WRAP_CLAMP, Texture::WRAP_MIRROR);
        auto comb = std::make_shared<TextureCombiner>();
        comb->setFunctions(TextureCombiner::DOT3_RGB, TextureCombiner::REPLACE);
        comb->setColorSource(0, TextureCombiner::TEXTURE, TextureCombiner::SRC_COLOR);
        comb->setColorSource(1, TextureCombiner::PRIMARY, TextureCombiner::ONE_MINUS_SRC_COLOR);
        comb->setScaling(2, 4);
        tex->setCombiner(comb);
        tex->setBlendColor({1.0f, 0.0f, 0.5f, 0.25f});
        tex->setCoordinateGeneration(Texture::SPHERE_MAP);
        tex->setTranslation({0.5f, 0.0f, 0.0f});
        app->setTexture(0, tex);
        auto fog = std::make_shared<Fog>();
        fog->setMode(Fog::EXPONENTIAL_SQUARED);
        fog->setColor({0.5f, 0.5f, 0.5f});
        fog->setDensity(0.02f);
        app->setFog(fog);

        group->setName("g");
        group->setTranslation({1.0f, 2.0f, 3.0f});
        group->setOrientation(90.0f, {0.0f, 1.0f, 0.0f});
        group->setScale({2.0f, 2.0f, 2.0f});
        group->setAlphaFactor(0.5f);
        group->setScope(4);
        group->addChild(triangleMesh(app));
        world->addChild(group);

        matrixGroup->setName("m");
        glm::mat4 m(1.0f);
        m[1][0] = 0.5f; // a shear: only a matrix says that
        m[3] = glm::vec4(4.0f, 5.0f, 6.0f, 1.0f);
        matrixGroup->setTransform(m);
        matrixGroup->setRenderingEnable(false);
        world->addChild(matrixGroup);

        perspective->setName("persp");
        perspective->setPerspective(60.0f, 0.0f, 0.5f, std::numeric_limits<float>::infinity());
        perspective->setTranslation({0.0f, 0.0f, 10.0f});
        world->addChild(perspective);
        parallel->setName("ortho");
        parallel->setParallel(4.0f, 2.0f, 0.1f, 50.0f);
        matrixGroup->addChild(parallel);
        world->setActiveCamera(perspective.get()); // not the first camera in traversal order

        ambient->setName("amb");
        ambient->setMode(Light::AMBIENT);
        ambient->setColor({0.3f, 0.3f, 0.3f});
        world->addChild(ambient);
        spot->setName("spot");
        spot->setMode(Light::SPOT);
        spot->setSpotAngle(30.0f);
        spot->setSpotExponent(8.0f);
        spot->setAttenuation(1.0f, 0.5f, 0.25f);
        spot->setIntensity(2.0f);
        spot->setScope(6);
        world->addChild(spot);

        auto bg = std::make_shared<Background>();
        bg->setColor({0.1f, 0.2f, 0.3f, 1.0f});
        bg->setDepthClearEnable(false);
        world->setBackground(bg);
        auto sceneFog = std::make_shared<Fog>();
        sceneFog->setMode(Fog::LINEAR);
        sceneFog->setLinear(20.0f, 70.0f);
        sceneFog->setColor({0.6f, 0.6f, 0.7f});
        world->setFog(sceneFog);
    }
};

const json& nodeNamed(const json& doc, const std::string& name) {
    for (const json& n : doc["nodes"])
        if (n.value("name", "") == name) return n;
    FAIL("no node named " << name);
    static json none;
    return none;
}

int nodeIndexNamed(const json& doc, const std::string& name) {
    for (std::size_t i = 0; i < doc["nodes"].size(); ++i)
        if (doc["nodes"][i].value("name", "") == name) return int(i);
    return -1;
}

} // namespace

TEST_CASE("GltfExport: positions and texture coordinates are written with their scale and bias",
          "[loaders][gltf][export]") {
    RichScene s;
    const fs::path file = out("rich.gltf");
    exportGltf(*s.world, file);
    const json doc = jsonOf(file);
    const json& prim = doc["meshes"][0]["primitives"][0];
    // M3G: value · scale + bias, on SHORT positions (0,0,0) (2,0,0) (0,4,0), scale 0.5, bias (1,2,3).
    const std::vector<float> positions = floatsOf(doc, file, prim["attributes"]["POSITION"].get<int>());
    CHECK(positions == std::vector<float>{1, 2, 3, 2, 2, 3, 1, 4, 3});
    const json& pa = doc["accessors"][prim["attributes"]["POSITION"].get<std::size_t>()];
    CHECK(pa["min"] == json::array({1.0, 2.0, 3.0}));
    CHECK(pa["max"] == json::array({2.0, 4.0, 3.0}));
    CHECK(pa["type"] == "VEC3");
    // Texture coordinates (0,0) (10,0) (0,10), scale 0.1, bias (0.5, 0.25).
    const std::vector<float> tc = floatsOf(doc, file, prim["attributes"]["TEXCOORD_0"].get<int>());
    const float ten = 10.0f * 0.1f;
    CHECK(tc == std::vector<float>{0.5f, 0.25f, ten + 0.5f, 0.25f, 0.5f, ten + 0.25f});
    const json& ia = doc["accessors"][prim["indices"].get<std::size_t>()];
    CHECK(ia["componentType"] == 5123); // UNSIGNED_SHORT for 3 vertices
    CHECK(ia["count"] == 3);
    CHECK(prim.count("mode") == 0); // TRIANGLES, the default
    // Lit without colour tracking: no COLOR_0 (M3G ignores vertex colours there).
    CHECK(prim["attributes"].count("COLOR_0") == 0);
}

TEST_CASE("GltfExport: nodes carry TRS, or the composite matrix when a generic matrix is set",
          "[loaders][gltf][export]") {
    RichScene s;
    const fs::path file = out("rich.gltf");
    exportGltf(*s.world, file);
    const json doc = jsonOf(file);
    const json& g = nodeNamed(doc, "g");
    CHECK(g["translation"] == json::array({1.0, 2.0, 3.0}));
    CHECK(g["scale"] == json::array({2.0, 2.0, 2.0}));
    // 90° about +Y: (x, y, z, w) = (0, sin 45°, 0, cos 45°).
    REQUIRE(g["rotation"].size() == 4);
    CHECK(g["rotation"][0].get<double>() == Approx(0.0).margin(1e-7));
    CHECK(g["rotation"][1].get<double>() == Approx(std::sqrt(0.5)).epsilon(1e-6));
    CHECK(g["rotation"][2].get<double>() == Approx(0.0).margin(1e-7));
    CHECK(g["rotation"][3].get<double>() == Approx(std::sqrt(0.5)).epsilon(1e-6));
    CHECK(g.count("matrix") == 0);
    // The mesh child (identity, default state) is folded into g's node.
    CHECK(g.count("mesh") == 1);
    CHECK(g.count("children") == 0);
    const json& m = nodeNamed(doc, "m");
    REQUIRE(m["matrix"].size() == 16);
    const float expected[16] = {1, 0, 0, 0, 0.5f, 1, 0, 0, 0, 0, 1, 0, 4, 5, 6, 1}; // column-major
    for (int i = 0; i < 16; ++i) CHECK(m["matrix"][std::size_t(i)].get<double>() == double(expected[i]));
    CHECK(m.count("translation") == 0);
}

TEST_CASE("GltfExport: the material's TESSERA_m3g block holds the whole appearance", "[loaders][gltf][export]") {
    RichScene s;
    const fs::path file = out("rich.gltf");
    exportGltf(*s.world, file);
    const json doc = jsonOf(file);
    REQUIRE(doc["materials"].size() == 1);
    const json& mat = doc["materials"][0];
    // Core material: what another renderer needs — baseColorFactor = diffuse.
    const json& base = mat["pbrMetallicRoughness"]["baseColorFactor"];
    CHECK(base == json::array({0.4, 0.5, 0.6, 0.7}));
    const json& e = mat["extensions"]["TESSERA_m3g"];
    CHECK(e["layer"] == 3);
    CHECK(e["lighting"]["ambient"] == json::array({0.1, 0.2, 0.3}));
    CHECK(e["lighting"]["diffuse"] == json::array({0.4, 0.5, 0.6, 0.7}));
    CHECK(e["lighting"]["emissive"] == json::array({0.05, 0.0, 0.0}));
    CHECK(e["lighting"]["specular"] == json::array({0.9, 0.8, 0.7}));
    CHECK(e["lighting"]["shininess"] == 20.0);
    CHECK(e["lighting"]["vertexColorTracking"] == false);
    CHECK(e["polygonMode"] == json::parse(R"({"culling":"FRONT","winding":"CW","shading":"FLAT",
        "twoSidedLighting":false,"localCameraLighting":true,"perspectiveCorrection":true})"));
    const json& c = e["compositingMode"];
    CHECK(c["blender"] == json::parse(R"({"srcColor":"SRC_ALPHA","dstColor":"ONE_MINUS_CONSTANT_COLOR",
        "srcAlpha":"ONE","dstAlpha":"ZERO","colorEquation":"SUBTRACT","alphaEquation":"MAX",
        "constant":[0.25,0.5,0.75,1.0]})"));
    CHECK(c["logicOp"] == "XOR");
    CHECK(c["alphaTest"] == json::parse(R"({"func":"GEQUAL","ref":0.25})"));
    CHECK(c["depthTest"] == true);
    CHECK(c["depthFunc"] == "GREATER");
    CHECK(c["depthWrite"] == false);
    CHECK(c["depthOffset"] == json::array({-1.0, -2.0}));
    CHECK(c["colorWriteMask"] == json::array({true, true, true, false}));
    CHECK(c["scissor"] == json::array({1, 2, 30, 40}));
    CHECK(c["stencil"]["front"] == json::parse(R"({"func":"EQUAL","ref":3,"valueMask":15,"writeMask":255,
        "fail":"ZERO","depthFail":"INCR_WRAP","depthPass":"INVERT"})"));
    CHECK(c["stencil"]["back"] == json::parse(R"({"func":"ALWAYS","ref":0,"valueMask":255,"writeMask":240,
        "fail":"KEEP","depthFail":"KEEP","depthPass":"KEEP"})"));
    REQUIRE(e["textures"].size() == 1);
    const json& u = e["textures"][0];
    CHECK(u["texture"]["texCoord"] == 0);
    CHECK(u["coordinates"] == "SPHERE_MAP");
    CHECK(u["format"] == "RGB");
    CHECK(u["blendColor"] == json::array({1.0, 0.0, 0.5, 0.25}));
    CHECK(u["function"]["combine"]["rgb"] == json::parse(R"({"function":"DOT3_RGB",
        "sources":["TEXTURE","PRIMARY","CONSTANT"],"operands":["SRC_COLOR","ONE_MINUS_SRC_COLOR","SRC_ALPHA"],
        "scale":2})"));
    CHECK(u["function"]["combine"]["alpha"]["function"] == "REPLACE");
    CHECK(u["function"]["combine"]["alpha"]["scale"] == 4);
    // The unit's matrix: translation (0.5, 0, 0), column-major.
    json matrix = json::array({1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.5, 0.0, 0.0, 1.0});
    CHECK(u["matrix"] == matrix);
    CHECK(e["fog"] == json::parse(R"({"mode":"EXP2","color":[0.5,0.5,0.5],"density":0.02,"near":0.0,"far":1.0})"));
    // The sampler of the texture: GL's enums for NEAREST_MIPMAP_LINEAR / NEAREST, CLAMP / MIRROR.
    const json& tex = doc["textures"][u["texture"]["index"].get<std::size_t>()];
    CHECK(doc["samplers"][tex["sampler"].get<std::size_t>()] ==
          json::parse(R"({"minFilter":9986,"magFilter":9728,"wrapS":33071,"wrapT":33648})"));
    // The combiner unit is not a plain MODULATE unit: no core baseColorTexture.
    CHECK(mat["pbrMetallicRoughness"].count("baseColorTexture") == 0);
    CHECK(doc["extensionsUsed"].dump().find("TESSERA_m3g") != std::string::npos);
    CHECK(doc.count("extensionsRequired") == 0);
}

TEST_CASE("GltfExport: every alpha function and per-channel colour mask is written and read back",
          "[loaders][gltf][export]") {
    const CompositingMode::CompareFunc funcs[] = {CompositingMode::NEVER,   CompositingMode::LESS,
                                                  CompositingMode::EQUAL,   CompositingMode::LEQUAL,
                                                  CompositingMode::GREATER, CompositingMode::NOTEQUAL,
                                                  CompositingMode::GEQUAL};
    const char* names[] = {"NEVER", "LESS", "EQUAL", "LEQUAL", "GREATER", "NOTEQUAL", "GEQUAL"};
    for (int i = 0; i < 7; ++i) {
        INFO(names[i]);
        auto cm = std::make_shared<CompositingMode>();
        cm->setAlphaTest(funcs[i], 0.375f);
        cm->setColorWriteMask(i % 2 == 0, true, i % 3 == 0, i < 4);
        auto app = std::make_shared<Appearance>();
        app->setCompositingMode(cm);
        auto world = std::make_shared<World>();
        world->addChild(triangleMesh(app));
        const fs::path file = out(std::string("alpha-") + names[i] + ".gltf");
        exportGltf(*world, file);
        const json doc = jsonOf(file);
        const json& c = doc["materials"][0]["extensions"]["TESSERA_m3g"]["compositingMode"];
        CHECK(c["alphaTest"]["func"] == names[i]);
        CHECK(c["alphaTest"]["ref"] == 0.375);
        CHECK(c["colorWriteMask"] == json::array({i % 2 == 0, true, i % 3 == 0, i < 4}));
        // glTF's MASK is GEQUAL: only that function may become alphaMode MASK.
        CHECK((doc["materials"][0].value("alphaMode", std::string("OPAQUE")) == "MASK") == (i == 6));

        auto back = tessera::loaders::importGltf(file);
        const Mesh* mesh = nullptr;
        for (Node* n = back.world.get(); n && !mesh;) {
            mesh = dynamic_cast<const Mesh*>(n);
            auto* g = dynamic_cast<Group*>(n);
            n = g && g->getChildCount() > 0 ? g->getChild(0) : nullptr;
        }
        REQUIRE(mesh);
        const CompositingMode& read = *mesh->getAppearance(0)->getCompositingMode();
        CHECK(read.getAlphaFunc() == funcs[i]);
        CHECK(read.getAlphaThreshold() == 0.375f);
        CHECK(read.getColorWriteMask() == cm->getColorWriteMask());
    }
}

TEST_CASE("GltfExport: cameras, lights, node and scene extensions", "[loaders][gltf][export]") {
    RichScene s;
    const fs::path file = out("rich.gltf");
    exportGltf(*s.world, file);
    const json doc = jsonOf(file);

    const json& persp = doc["cameras"][nodeNamed(doc, "persp")["camera"].get<std::size_t>()];
    CHECK(persp["type"] == "perspective");
    CHECK(persp["perspective"]["yfov"].get<double>() == Approx(M_PI / 3.0).epsilon(1e-6));
    CHECK(persp["perspective"]["znear"] == 0.5);
    CHECK(persp["perspective"].count("aspectRatio") == 0); // aspect 0: the viewport's
    CHECK(persp["perspective"].count("zfar") == 0);        // infinite
    // The parallel camera (identity transform, default state) is folded into its parent's node.
    const json& ortho = doc["cameras"][nodeNamed(doc, "m")["camera"].get<std::size_t>()];
    CHECK(ortho["name"] == "ortho");
    CHECK(ortho["type"] == "orthographic");
    CHECK(ortho["orthographic"]["ymag"] == 2.0); // half the height 4
    CHECK(ortho["orthographic"]["xmag"] == 4.0); // aspect 2
    CHECK(ortho["orthographic"]["zfar"] == 50.0);

    const json& lights = doc["extensions"]["KHR_lights_punctual"]["lights"];
    const json& amb = lights[nodeNamed(doc, "amb")["extensions"]["KHR_lights_punctual"]["light"].get<std::size_t>()];
    CHECK(amb["type"] == "directional");
    CHECK(amb["extensions"]["TESSERA_m3g"]["mode"] == "AMBIENT");
    CHECK(amb["color"] == json::array({0.3, 0.3, 0.3}));
    const json& spot = lights[nodeNamed(doc, "spot")["extensions"]["KHR_lights_punctual"]["light"].get<std::size_t>()];
    CHECK(spot["type"] == "spot");
    CHECK(spot["intensity"] == 2.0);
    CHECK(spot["spot"]["outerConeAngle"].get<double>() == Approx(M_PI / 6.0).epsilon(1e-6));
    CHECK(spot["extensions"]["TESSERA_m3g"] ==
          json::parse(R"({"attenuation":[1.0,0.5,0.25],"spotExponent":8.0,"scope":6})"));

    CHECK(nodeNamed(doc, "g")["extensions"]["TESSERA_m3g"] == json::parse(R"({"alphaFactor":0.5,"scope":4})"));
    CHECK(nodeNamed(doc, "m")["extensions"]["TESSERA_m3g"] == json::parse(R"({"renderingEnabled":false})"));
    CHECK(nodeNamed(doc, "persp").count("extensions") == 0);

    const json& scene = doc["scenes"][doc["scene"].get<std::size_t>()];
    const json& se = scene["extensions"]["TESSERA_m3g"];
    // The active camera is not the first in traversal order, so it is named.
    CHECK(se["activeCamera"] == nodeIndexNamed(doc, "persp"));
    CHECK(se["background"] ==
          json::parse(R"({"color":[0.1,0.2,0.3,1.0],"colorClear":true,"depthClear":false})"));
    CHECK(se["fog"] == json::parse(R"({"mode":"LINEAR","color":[0.6,0.6,0.7],"density":1.0,"near":20.0,"far":70.0})"));
    // Scene roots in the world's order.
    std::vector<std::string> roots;
    for (const json& r : scene["nodes"]) roots.push_back(doc["nodes"][r.get<std::size_t>()].value("name", ""));
    CHECK(roots == std::vector<std::string>{"g", "m", "persp", "amb", "spot"});
}

TEST_CASE("GltfExport: a .glb holds the JSON, the buffer and the images", "[loaders][gltf][export]") {
    RichScene s;
    const fs::path file = out("rich.glb");
    exportGltf(*s.world, file);
    const auto b = bytesOf(file);
    REQUIRE(b.size() >= 28);
    auto u32 = [&](std::size_t at) {
        return std::uint32_t(b[at]) | std::uint32_t(b[at + 1]) << 8 | std::uint32_t(b[at + 2]) << 16 |
               std::uint32_t(b[at + 3]) << 24;
    };
    CHECK(std::string(b.begin(), b.begin() + 4) == "glTF");
    CHECK(u32(4) == 2);
    CHECK(u32(8) == b.size());
    const std::uint32_t jsonLength = u32(12);
    CHECK(jsonLength % 4 == 0);
    CHECK(u32(16) == 0x4E4F534A);
    const json doc = json::parse(std::string(b.begin() + 20, b.begin() + 20 + jsonLength));
    const std::size_t binAt = 20 + jsonLength;
    REQUIRE(b.size() >= binAt + 8);
    CHECK(u32(binAt + 4) == 0x004E4942);
    CHECK(u32(binAt) == doc["buffers"][0]["byteLength"].get<std::uint32_t>());
    CHECK(doc["buffers"][0].count("uri") == 0);
    REQUIRE(doc["images"].size() == 1);
    CHECK(doc["images"][0]["mimeType"] == "image/png");
    // The embedded PNG decodes to the texture's pixels.
    auto back = importGltf(file);
    auto c = collect(*back.world);
    REQUIRE(c.meshes.size() == 1);
    // The core material has no baseColorTexture (the unit uses a combiner): read the image directly.
    const json& view = doc["bufferViews"][doc["images"][0]["bufferView"].get<std::size_t>()];
    const std::size_t at = binAt + 8 + view["byteOffset"].get<std::size_t>();
    std::vector<std::uint8_t> png(b.begin() + std::ptrdiff_t(at),
                                  b.begin() + std::ptrdiff_t(at + view["byteLength"].get<std::size_t>()));
    auto image = readImage(png, "png", "");
    CHECK(image->getFormat() == Image2D::RGB);
    CHECK(image->pixels() == checker()->pixels());
}

TEST_CASE("GltfExport: content glTF cannot hold is refused, naming the object", "[loaders][gltf][export]") {
    auto refused = [](World& w) -> std::string {
        try {
            exportGltf(w, out("refused.gltf"));
        } catch (const tessera::Error& e) {
            CHECK(e.code() == ErrorCode::IllegalArgument);
            return e.what();
        }
        return "(nothing thrown)";
    };
    {
        World w;
        auto sprite = std::make_shared<Sprite3D>(true, checker(), nullptr);
        sprite->setName("label");
        w.addChild(sprite);
        CHECK_THAT(refused(w), Catch::Contains("Sprite3D 'label'"));
    }
    {
        World w;
        auto camera = std::make_shared<Camera>();
        camera->setName("odd");
        camera->setGeneric(glm::mat4(2.0f));
        w.addChild(camera);
        CHECK_THAT(refused(w), Catch::Contains("Camera 'odd'") && Catch::Contains("GENERIC"));
    }
    {
        World w;
        auto mesh = triangleMesh(std::make_shared<Appearance>());
        auto tc = std::make_shared<VertexArray>(3, 3, VertexArray::FLOAT);
        mesh->getVertexBuffer()->setTexCoords(1, tc);
        w.addChild(mesh);
        CHECK_THAT(refused(w), Catch::Contains("Mesh 'tri'") && Catch::Contains("3 components"));
    }
}

TEST_CASE("GltfExport: names that are not UTF-8 are written with U+FFFD", "[loaders][gltf][export]") {
    World w;
    auto g = std::make_shared<Group>();
    g->setName("caf\xe9"); // Latin-1 é: not UTF-8
    w.addChild(g);
    for (const char* name : {"latin1.gltf", "latin1.glb"}) {
        REQUIRE_NOTHROW(exportGltf(w, out(name)));
        auto back = importGltf(out(name));
        REQUIRE(back.world->getChildCount() >= 1);
        CHECK(back.world->getChild(0)->getName() == "caf\xef\xbf\xbd");
    }
}

TEST_CASE("GltfExport: the Khronos validator finds no errors", "[loaders][gltf][export][validator]") {
    fs::path script;
    if (const char* env = std::getenv("TESSERA_GLTF_VALIDATOR")) script = env;
    for (const fs::path& candidate : {fs::path("/work/shared/tools/validate.js"), fs::path("/tmp/gltf-tools/validate.js")})
        if (script.empty() && fs::exists(candidate.parent_path() / "validator/node_modules/gltf-validator"))
            script = candidate;
    if (script.empty() || std::system("node --version > /dev/null 2>&1") != 0) {
        WARN("SKIPPED: node or the glTF validator is not installed (set TESSERA_GLTF_VALIDATOR to validate.js)");
        return;
    }
    std::vector<fs::path> files;
    {
        RichScene s;
        exportGltf(*s.world, out("validate-rich.gltf"));
        exportGltf(*s.world, out("validate-rich.glb"));
        files = {out("validate-rich.gltf"), out("validate-rich.glb")};
        AnimatedScene animated;
        exportGltf(*animated.world, out("validate-animated.gltf"));
        files.push_back(out("validate-animated.gltf"));
    }
    for (const char* model : {"BoxTextured/glTF/BoxTextured.gltf", "AlphaBlendModeTest/glTF/AlphaBlendModeTest.gltf",
                              "Cameras/glTF/Cameras.gltf", "InterpolationTest/glTF/InterpolationTest.gltf"}) {
        const auto file = sample(model);
        if (file.empty()) continue;
        auto r = importGltf(file);
        const fs::path o = out("validate-" + file.stem().string() + ".glb");
        exportGltf(*r.world, o, exportOptionsFor(r));
        files.push_back(o);
    }
    for (const auto& f : files) {
        INFO(f.string());
        const fs::path report = f.string() + ".report.json";
        const std::string cmd = "node '" + script.string() + "' '" + f.string() + "' > '" + report.string() + "' 2>&1";
        const int status = std::system(cmd.c_str());
        const std::string text(std::istreambuf_iterator<char>(*std::make_unique<std::ifstream>(report)), {});
        INFO(text);
        CHECK(status == 0);
        const json summary = json::parse(text, nullptr, false);
        REQUIRE(!summary.is_discarded());
        CHECK(summary["errors"] == 0);
    }
}
