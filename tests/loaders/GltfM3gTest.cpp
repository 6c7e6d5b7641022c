// GltfM3g: the TESSERA_m3g extension (GLTF-MAPPING.md §2, §3) and
// KHR_node_visibility on tiny files written by the test (M3gTestScene.h): each
// field group against the engine object it must set, the partial-field readings
// of §3.1, and rendered pixels where the mapping decides what is drawn.
#include "M3gTestScene.h"

#include <engine/Background.h>
#include <engine/TextureCube.h>

#include <utility>

using namespace m3g_test;
using namespace tessera;
using loaders_test::collect;

namespace {

Light* lightNamed(World& world, const std::string& name) {
    for (Light* l : collect(world).lights)
        if (l->getName() == name) return l;
    return nullptr;
}

} // namespace

TEST_CASE("GltfM3g: lighting replaces the PBR colours field by field", "[loaders][gltf][m3g]") {
    json doc = quad({0.5f, 0.25f, 1.0f, 1.0f});
    doc["materials"][0]["extensions"].erase("KHR_materials_unlit");
    doc["materials"][0]["pbrMetallicRoughness"]["roughnessFactor"] = 1.0;
    SECTION("every field") {
        ext(doc["materials"][0])["lighting"] = {{"ambient", {0.1, 0.2, 0.3}}, {"diffuse", {0.4, 0.5, 0.6, 0.7}},
                                                {"emissive", {0.01, 0.02, 0.03}}, {"specular", {0.9, 0.8, 0.7}},
                                                {"shininess", 17}, {"vertexColorTracking", true}};
        auto r = load(doc, "lighting_full");
        auto mat = quadAppearance(r)->getMaterial();
        REQUIRE(mat);
        CHECK(mat->getColor(Material::AMBIENT).g == Approx(0.2f));
        CHECK(mat->getColor(Material::DIFFUSE) == glm::vec4(0.4f, 0.5f, 0.6f, 0.7f));
        CHECK(mat->getColor(Material::EMISSIVE).b == Approx(0.03f));
        CHECK(mat->getColor(Material::SPECULAR).r == Approx(0.9f));
        CHECK(mat->getShininess() == 17.0f);
        CHECK(mat->isVertexColorTrackingEnabled());
    }
    SECTION("only shininess keeps diffuse = baseColorFactor (§3.1)") {
        ext(doc["materials"][0])["lighting"] = {{"shininess", 5}};
        auto r = load(doc, "lighting_partial");
        auto mat = quadAppearance(r)->getMaterial();
        REQUIRE(mat);
        CHECK(mat->getShininess() == 5.0f);
        CHECK(mat->getColor(Material::DIFFUSE) == glm::vec4(0.5f, 0.25f, 1.0f, 1.0f));
        CHECK(mat->getColor(Material::AMBIENT) == glm::vec4(0.5f, 0.25f, 1.0f, 1.0f));
        // roughness 1: specular = mix(0.04, base, metallic) × (1 − 1) = 0
        CHECK(mat->getColor(Material::SPECULAR) == glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    }
    SECTION("null: no Material, the vertex colour is the base colour") {
        ext(doc["materials"][0])["lighting"] = nullptr;
        auto r = load(doc, "lighting_null");
        CHECK_FALSE(quadAppearance(r)->getMaterial());
        auto px = pixel(render(*r.world), 4, 4);
        CHECK(px == std::array<int, 4>{128, 64, 255, 255});
    }
}

TEST_CASE("GltfM3g: layer and polygonMode", "[loaders][gltf][m3g]") {
    json doc = quad();
    ext(doc["materials"][0]) = {{"layer", -7},
                                {"polygonMode",
                                 {{"culling", "FRONT"}, {"winding", "CW"}, {"shading", "FLAT"},
                                  {"twoSidedLighting", true}, {"localCameraLighting", true},
                                  {"perspectiveCorrection", false}}}};
    SECTION("all fields") {
        auto r = load(doc, "polygon");
        auto app = quadAppearance(r);
        CHECK(app->getLayer() == -7);
        const auto& pm = *app->getPolygonMode();
        CHECK(pm.getCulling() == PolygonMode::CULL_FRONT);
        CHECK(pm.getWinding() == PolygonMode::WINDING_CW);
        CHECK(pm.getShading() == PolygonMode::SHADE_FLAT);
        CHECK(pm.isTwoSidedLightingEnabled());
        CHECK(pm.isLocalCameraLightingEnabled());
        CHECK_FALSE(pm.isPerspectiveCorrectionEnabled());
    }
    SECTION("a mirroring node flips the explicit winding too (§3.4)") {
        doc["nodes"][0]["scale"] = {-1, 1, 1};
        auto r = load(doc, "polygon_mirrored");
        CHECK(quadAppearance(r)->getPolygonMode()->getWinding() == PolygonMode::WINDING_CCW);
    }
    SECTION("only culling keeps doubleSided's two-sided lighting") {
        doc["materials"][0]["doubleSided"] = true;
        ext(doc["materials"][0]) = {{"polygonMode", {{"culling", "BACK"}}}};
        auto r = load(doc, "polygon_partial");
        const auto& pm = *quadAppearance(r)->getPolygonMode();
        CHECK(pm.getCulling() == PolygonMode::CULL_BACK);
        CHECK(pm.isTwoSidedLightingEnabled());
        CHECK(pm.getWinding() == PolygonMode::WINDING_CCW);
    }
}

TEST_CASE("GltfM3g: compositingMode fields", "[loaders][gltf][m3g]") {
    json doc = quad();
    auto& cm = ext(doc["materials"][0])["compositingMode"];
    SECTION("stencil only keeps alphaMode BLEND's blending and depth write (§3.1)") {
        doc["materials"][0]["alphaMode"] = "BLEND";
        cm = {{"stencil",
               {{"front", {{"func", "NOTEQUAL"}, {"ref", 3}, {"valueMask", 15}, {"writeMask", 7}, {"fail", "INCR"},
                           {"depthFail", "DECR_WRAP"}, {"depthPass", "INVERT"}}}}}};
        auto r = load(doc, "stencil");
        const auto& c = *quadAppearance(r)->getCompositingMode();
        CHECK(c.getBlending() == CompositingMode::ALPHA);
        CHECK_FALSE(c.isDepthWriteEnabled());
        CHECK_FALSE(c.getBlender());
        REQUIRE(c.getStencil());
        const auto& f = c.getStencil()->getFace(Stencil::FRONT);
        CHECK(f.func == Stencil::NOTEQUAL);
        CHECK(f.ref == 3);
        CHECK(f.valueMask == 15);
        CHECK(f.writeMask == 7);
        CHECK(f.stencilFail == Stencil::INCR);
        CHECK(f.depthFail == Stencil::DECR_WRAP);
        CHECK(f.depthPass == Stencil::INVERT);
        // the back face was not given: GL's defaults
        const auto& b = c.getStencil()->getFace(Stencil::BACK);
        CHECK(b.func == Stencil::ALWAYS);
        CHECK(b.ref == 0);
        CHECK(b.valueMask == 255);
        CHECK(b.depthPass == Stencil::KEEP);
    }
    SECTION("a blender with only srcColor keeps alphaMode's other factors (§3.1)") {
        doc["materials"][0]["alphaMode"] = "BLEND";
        cm = {{"blender", {{"srcColor", "ONE"}}}};
        auto r = load(doc, "blender_partial");
        const auto& b = quadAppearance(r)->getCompositingMode()->getBlender();
        REQUIRE(b);
        CHECK(b->getSourceColorFactor() == Blender::ONE);
        CHECK(b->getSourceAlphaFactor() == Blender::SRC_ALPHA);
        CHECK(b->getDestinationColorFactor() == Blender::ONE_MINUS_SRC_ALPHA);
        CHECK(b->getDestinationAlphaFactor() == Blender::ONE_MINUS_SRC_ALPHA);
        CHECK(b->getColorEquation() == Blender::FUNC_ADD);
    }
    SECTION("a blender on a preset keeps the preset's factors; every field") {
        cm = {{"blending", "MODULATE_X2"},
              {"blender", {{"dstAlpha", "CONSTANT_ALPHA"}, {"colorEquation", "REVERSE_SUBTRACT"},
                           {"alphaEquation", "MAX"}, {"constant", {0.1, 0.2, 0.3, 0.4}}}}};
        auto r = load(doc, "blender_preset");
        const auto& b = quadAppearance(r)->getCompositingMode()->getBlender();
        REQUIRE(b);
        // MODULATE_X2 is C = Cs·Cd + Cd·Cs: DST_COLOR, SRC_COLOR
        CHECK(b->getSourceColorFactor() == Blender::DST_COLOR);
        CHECK(b->getSourceAlphaFactor() == Blender::DST_COLOR);
        CHECK(b->getDestinationColorFactor() == Blender::SRC_COLOR);
        CHECK(b->getDestinationAlphaFactor() == Blender::CONSTANT_ALPHA);
        CHECK(b->getColorEquation() == Blender::FUNC_REVERSE_SUBTRACT);
        CHECK(b->getAlphaEquation() == Blender::MAX);
        CHECK(b->getBlendColor() == glm::vec4(0.1f, 0.2f, 0.3f, 0.4f));
    }
    SECTION("depth, offset, write masks, logic op, scissor, alpha test") {
        cm = {{"depthTest", false}, {"depthFunc", "GREATER"}, {"depthWrite", false}, {"depthOffset", {1.5, -2}},
              {"colorWriteMask", {false, false, false, true}}, {"logicOp", "NAND"}, {"scissor", {1, 2, 3, 4}},
              {"alphaTest", {{"func", "GEQUAL"}, {"ref", 0.25}}}};
        auto r = load(doc, "compositing_misc");
        const auto& c = *quadAppearance(r)->getCompositingMode();
        CHECK_FALSE(c.isDepthTestEnabled());
        CHECK(c.getDepthFunc() == CompositingMode::GREATER);
        CHECK_FALSE(c.isDepthWriteEnabled());
        CHECK(c.getDepthOffsetFactor() == 1.5f);
        CHECK(c.getDepthOffsetUnits() == -2.0f);
        CHECK_FALSE(c.isColorWriteEnabled());
        CHECK(c.isAlphaWriteEnabled());
        CHECK(c.getLogicOp() == CompositingMode::LOGIC_NAND);
        CHECK(c.isScissorEnabled());
        CHECK(c.getScissor() == std::array<int, 4>{1, 2, 3, 4});
        CHECK(c.getAlphaThreshold() == 0.25f);
        CHECK(c.getAlphaFunc() == CompositingMode::GEQUAL);
        CHECK(c.getColorWriteMask() == std::array<bool, 4>{false, false, false, true});
    }
    SECTION("every alpha-test function, and a per-channel write mask") {
        const std::pair<const char*, CompositingMode::CompareFunc> funcs[] = {
            {"NEVER", CompositingMode::NEVER},     {"LESS", CompositingMode::LESS},
            {"EQUAL", CompositingMode::EQUAL},     {"LEQUAL", CompositingMode::LEQUAL},
            {"GREATER", CompositingMode::GREATER}, {"NOTEQUAL", CompositingMode::NOTEQUAL},
            {"GEQUAL", CompositingMode::GEQUAL},   {"ALWAYS", CompositingMode::ALWAYS}};
        for (const auto& [name, func] : funcs) {
            INFO(name);
            cm = {{"alphaTest", {{"func", name}, {"ref", 0.625}}}, {"colorWriteMask", {true, false, true, true}}};
            auto r = load(doc, std::string("alpha_func_") + name);
            const auto& c = *quadAppearance(r)->getCompositingMode();
            CHECK(c.getAlphaFunc() == func);
            CHECK(c.getAlphaThreshold() == 0.625f);
            CHECK(c.getColorWriteMask() == std::array<bool, 4>{true, false, true, true});
        }
        cm = {{"alphaTest", {{"func", "GEQUAL"}, {"ref", 0}}}}; // M3G's threshold 0: no test
        auto r = load(doc, "alpha_gequal_0");
        CHECK(quadAppearance(r)->getCompositingMode()->getAlphaFunc() == CompositingMode::ALWAYS);
    }
}

TEST_CASE("GltfM3g: rendered alpha test, scissor and logic op", "[loaders][gltf][m3g][render]") {
    json doc = quad({1.0f, 1.0f, 0.0f, 0.4f});
    ext(doc["scenes"][0])["background"] = {{"color", {1, 0, 0, 1}}};
    auto& cm = ext(doc["materials"][0])["compositingMode"];
    const std::array<int, 4> red{255, 0, 0, 255}, yellow{255, 255, 0, 102};
    SECTION("alpha 0.4 fails GEQUAL 0.5 and passes GEQUAL 0.375") {
        cm = {{"alphaTest", {{"func", "GEQUAL"}, {"ref", 0.5}}}};
        CHECK(pixel(render(*load(doc, "alpha_fail").world), 3, 3) == red);
        cm = {{"alphaTest", {{"func", "GEQUAL"}, {"ref", 0.375}}}};
        CHECK(pixel(render(*load(doc, "alpha_pass").world), 3, 3) == yellow);
    }
    SECTION("alpha 0.4 (102 of 255) passes LESS 0.5, fails LESS 0.4 and passes NOTEQUAL 0.5") {
        cm = {{"alphaTest", {{"func", "LESS"}, {"ref", 0.5}}}};
        CHECK(pixel(render(*load(doc, "alpha_less_pass").world), 3, 3) == yellow);
        cm = {{"alphaTest", {{"func", "LESS"}, {"ref", 0.4}}}}; // 102 < 102 is false
        CHECK(pixel(render(*load(doc, "alpha_less_fail").world), 3, 3) == red);
        cm = {{"alphaTest", {{"func", "NOTEQUAL"}, {"ref", 0.5}}}};
        CHECK(pixel(render(*load(doc, "alpha_notequal").world), 3, 3) == yellow);
    }
    SECTION("colour write mask [true, false, true, true] keeps the background's green only") {
        ext(doc["scenes"][0])["background"] = {{"color", {0, 0, 1, 1}}};
        cm = {{"colorWriteMask", {true, false, true, true}}};
        // quad (255, 255, 0, 102) over (0, 0, 255, 255), every channel different:
        // R, B, A from the quad, G from the background
        const std::array<int, 4> expected{255, 0, 0, 102};
        CHECK(pixel(render(*load(doc, "mask_tftt").world), 3, 3) == expected);
        cm = {{"colorWriteMask", {false, true, false, true}}};
        const std::array<int, 4> expected2{0, 255, 255, 102}; // G, A from the quad
        CHECK(pixel(render(*load(doc, "mask_ftft").world), 3, 3) == expected2);
    }
    SECTION("scissor [0, 0, 8, 3]: the top three rows only (origin top-left)") {
        cm = {{"scissor", {0, 0, 8, 3}}};
        auto image = render(*load(doc, "scissor").world);
        for (int y = 0; y < 8; ++y) {
            INFO("row " << y);
            CHECK(pixel(image, 5, y) == (y < 3 ? yellow : red));
        }
    }
    SECTION("logic op XOR of the quad onto the background") {
        cm = {{"logicOp", "XOR"}};
        // (255, 255, 0, 102) XOR (255, 0, 0, 255), channel by channel
        const std::array<int, 4> expected{255 ^ 255, 255 ^ 0, 0 ^ 0, 102 ^ 255};
        CHECK(pixel(render(*load(doc, "logic_xor").world), 2, 6) == expected);
    }
}

TEST_CASE("GltfM3g: texture units", "[loaders][gltf][m3g]") {
    json doc = quad();
    // 2×1 RGB image: red, then (10, 20, 30)
    const int t = addImage(doc, "rgb2x1", Image2D::RGB, 2, 1, {255, 0, 0, 10, 20, 30});
    doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", t}};
    auto& units = ext(doc["materials"][0])["textures"];
    SECTION("an empty list replaces the default units") {
        units = json::array();
        auto r = load(doc, "units_empty");
        CHECK_FALSE(quadAppearance(r)->getTexture(0));
    }
    SECTION("function, blend colour, coordinates, matrix (column-major)") {
        json matrix = json::array();
        for (int i = 0; i < 16; ++i) matrix.push_back(i == 0 || i == 5 || i == 10 || i == 15 ? 1 : 0);
        matrix[12] = 0.25; // column 3, row 0: an s translation
        matrix[3] = 0.5;   // column 0, row 3: q depends on s
        units = {json::object(),
                 {{"texture", {{"index", t}, {"texCoord", 1}}}, {"function", "DECAL"},
                  {"blendColor", {0.1, 0.2, 0.3, 0.4}}, {"coordinates", "SPHERE_MAP"}, {"matrix", matrix}}};
        units[0] = {{"texture", {{"index", t}}}, {"function", "ADD"}};
        auto r = load(doc, "units_fields");
        auto app = quadAppearance(r);
        REQUIRE(app->getTexture(0));
        CHECK(app->getTexture(0)->getBlending() == Texture::FUNC_ADD);
        auto u1 = app->getTexture(1);
        REQUIRE(u1);
        CHECK(u1->getBlending() == Texture::FUNC_DECAL);
        CHECK(u1->getBlendColor() == glm::vec4(0.1f, 0.2f, 0.3f, 0.4f));
        CHECK(u1->getCoordinateGeneration() == Texture::SPHERE_MAP);
        CHECK(u1->getCoordinateSet() == 1);
        const glm::mat4 m = u1->getCompositeTransform();
        CHECK(m[3][0] == 0.25f); // glm: m[column][row]
        CHECK(m[0][3] == 0.5f);
        CHECK(m[1][1] == 1.0f);
        CHECK(m[3][1] == 0.0f);
    }
    SECTION("a combiner: absent fields keep TextureCombiner's defaults") {
        units = {{{"texture", {{"index", t}}},
                  {"function",
                   {{"combine",
                     {{"rgb", {{"function", "INTERPOLATE"}, {"sources", {"PRIMARY", "CONSTANT", "TEXTURE"}},
                               {"operands", {"ONE_MINUS_SRC_COLOR", "SRC_ALPHA", "SRC_COLOR"}}, {"scale", 4}}},
                      {"alpha", {{"function", "ADD_SIGNED"}, {"sources", {"PREVIOUS"}}}}}}}}}};
        auto r = load(doc, "units_combine");
        auto c = quadAppearance(r)->getTexture(0)->getCombiner();
        REQUIRE(c);
        CHECK(c->getColor().function == TextureCombiner::INTERPOLATE);
        CHECK(c->getColor().sources ==
              std::array{TextureCombiner::PRIMARY, TextureCombiner::CONSTANT, TextureCombiner::TEXTURE});
        CHECK(c->getColor().operands == std::array{TextureCombiner::ONE_MINUS_SRC_COLOR, TextureCombiner::SRC_ALPHA,
                                                   TextureCombiner::SRC_COLOR});
        CHECK(c->getColor().scale == 4);
        CHECK(c->getAlpha().function == TextureCombiner::ADD_SIGNED);
        // only source 0 given; GL's defaults for 1 and 2 (PREVIOUS, CONSTANT), operands SRC_ALPHA
        CHECK(c->getAlpha().sources ==
              std::array{TextureCombiner::PREVIOUS, TextureCombiner::PREVIOUS, TextureCombiner::CONSTANT});
        CHECK(c->getAlpha().operands[0] == TextureCombiner::SRC_ALPHA);
        CHECK(c->getAlpha().scale == 1);
    }
    SECTION("format ALPHA of an image without alpha takes its grey (§3.13)") {
        units = {{{"texture", {{"index", t}}}, {"format", "ALPHA"}}};
        auto r = load(doc, "units_alpha");
        auto tex = std::dynamic_pointer_cast<Texture2D>(quadAppearance(r)->getTexture(0));
        REQUIRE(tex);
        CHECK(tex->getImage()->getFormat() == Image2D::ALPHA);
        CHECK(tex->getImage()->pixels() == std::vector<std::uint8_t>{255, 10});
    }
    SECTION("format LUMINANCE_ALPHA of RGB: L = R, A = 1 (GL's conversion)") {
        units = {{{"texture", {{"index", t}}}, {"format", "LUMINANCE_ALPHA"}}};
        auto r = load(doc, "units_la");
        auto tex = std::dynamic_pointer_cast<Texture2D>(quadAppearance(r)->getTexture(0));
        REQUIRE(tex);
        CHECK(tex->getImage()->pixels() == std::vector<std::uint8_t>{255, 255, 10, 255});
    }
    SECTION("a cube map from the root's cubeMaps with its sampler") {
        json faces = json::array();
        for (int f = 0; f < 6; ++f)
            faces.push_back(addImage(doc, "face" + std::to_string(f), Image2D::RGB, 2, 2,
                                     std::vector<std::uint8_t>(12, std::uint8_t(40 * f))));
        doc["samplers"] = {{{"magFilter", 9728}, {"minFilter", 9729}}};
        ext(doc)["cubeMaps"] = {{{"faces", faces}, {"sampler", 0}}};
        units = {{{"cubeMap", 0}, {"coordinates", "REFLECTION_MAP"}, {"function", "REPLACE"}}};
        auto r = load(doc, "units_cube");
        auto cube = std::dynamic_pointer_cast<TextureCube>(quadAppearance(r)->getTexture(0));
        REQUIRE(cube);
        CHECK(cube->getFace(TextureCube::NEGATIVE_Z)->pixels()[0] == 200);
        CHECK(cube->getFace(TextureCube::POSITIVE_Y)->pixels()[0] == 80);
        CHECK(cube->getMagFilter() == Texture::FILTER_NEAREST);
        CHECK(cube->getMinFilter() == Texture::FILTER_LINEAR);
        CHECK(cube->getBlending() == Texture::FUNC_REPLACE);
        CHECK(cube->getCoordinateGeneration() == Texture::REFLECTION_MAP);
    }
}

TEST_CASE("GltfM3g: fog, background and active camera of a scene", "[loaders][gltf][m3g]") {
    json doc = quad();
    doc["materials"].push_back(doc["materials"][0]);
    doc["meshes"][0]["primitives"].push_back(doc["meshes"][0]["primitives"][0]);
    doc["meshes"][0]["primitives"][1]["material"] = 1;
    ext(doc["scenes"][0])["fog"] = {{"mode", "LINEAR"}, {"color", {0.6, 0.6, 0.7}}, {"near", 20}, {"far", 70}};
    ext(doc["materials"][0])["fog"] = {{"mode", "EXP2"}, {"density", 0.02}};
    ext(doc["materials"][1])["fog"] = nullptr;
    const int img = addImage(doc, "bg4x2", Image2D::LUMINANCE, 4, 2, {0, 1, 2, 3, 4, 5, 6, 7});
    ext(doc["scenes"][0])["background"] = {{"color", {0, 0, 0.5, 1}}, {"image", img},
                                           {"imageMode", {"REPEAT", "BORDER"}}, {"crop", {1, -1, 2, 3}},
                                           {"colorClear", false}, {"depthClear", false}};
    // a second camera, named by activeCamera
    doc["nodes"].push_back({{"camera", 0}, {"translation", {0, 0, 3}}, {"name", "second"}});
    doc["scenes"][0]["nodes"].push_back(2);
    ext(doc["scenes"][0])["activeCamera"] = 2;
    auto r = load(doc, "scene_ext");

    REQUIRE(r.world->getFog());
    CHECK(r.world->getFog()->getMode() == Fog::LINEAR);
    CHECK(r.world->getFog()->getNearDistance() == 20.0f);
    CHECK(r.world->getFog()->getFarDistance() == 70.0f);
    CHECK(r.world->getFog()->getColor().b == Approx(0.7f));
    auto meshes = collect(*r.world).meshes; // one Mesh per primitive
    REQUIRE(meshes.size() == 2);
    auto a0 = meshes[0]->getAppearance(0), a1 = meshes[1]->getAppearance(0);
    REQUIRE(a0->getFog());
    CHECK(a0->getFog()->getMode() == Fog::EXPONENTIAL_SQUARED);
    CHECK(a0->getFog()->getDensity() == Approx(0.02f));
    CHECK_FALSE(a1->getFog());
    CHECK_FALSE(a1->isSceneFogEnabled());
    CHECK(a0->isSceneFogEnabled());

    const auto& bg = *r.world->getBackground();
    CHECK(bg.getColor() == glm::vec4(0, 0, 0.5f, 1));
    REQUIRE(bg.getImage());
    CHECK(bg.getImage()->getFormat() == Image2D::RGB); // grey expanded for Background
    CHECK(bg.getImage()->pixels()[3 * 5 + 1] == 5);
    CHECK(bg.getImageModeX() == Background::REPEAT);
    CHECK(bg.getImageModeY() == Background::BORDER);
    CHECK(bg.getCropX() == 1);
    CHECK(bg.getCropY() == -1);
    CHECK(bg.getCropWidth() == 2);
    CHECK(bg.getCropHeight() == 3);
    CHECK_FALSE(bg.isColorClearEnabled());
    CHECK_FALSE(bg.isDepthClearEnabled());

    REQUIRE(r.world->getActiveCamera());
    CHECK(r.world->getActiveCamera()->getName() == "second");
    // the headlight follows the active camera (a sibling of it)
    REQUIRE(r.headlight);
    CHECK(r.headlight->getParent() == r.world->getActiveCamera()->getParent());
}

TEST_CASE("GltfM3g: lights — AMBIENT mode, attenuation, spot exponent, scope", "[loaders][gltf][m3g]") {
    json doc = quad();
    doc["extensionsUsed"].push_back("KHR_lights_punctual");
    doc["extensions"]["KHR_lights_punctual"]["lights"] = {
        {{"type", "point"}, {"name", "p"}, {"color", {0.3, 0.3, 0.3}}},
        {{"type", "spot"}, {"name", "s"}, {"spot", {{"outerConeAngle", 0.5}}}}};
    ext(doc["extensions"]["KHR_lights_punctual"]["lights"][1]) = {
        {"attenuation", {1, 0.5, 0.25}}, {"spotExponent", 12}, {"scope", 6}};
    doc["nodes"].push_back({{"name", "p"}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
    doc["nodes"].push_back({{"name", "s"},
                            {"extensions", {{"KHR_lights_punctual", {{"light", 1}}}, {"TESSERA_m3g", {{"scope", 3}}}}}});
    doc["scenes"][0]["nodes"] = {0, 1, 2, 3};
    SECTION("without AMBIENT the implicit ambient is there") {
        auto r = load(doc, "lights_plain");
        CHECK(lightNamed(*r.world, "ambient"));
        Light* s = lightNamed(*r.world, "s");
        REQUIRE(s);
        CHECK(s->getMode() == Light::SPOT);
        CHECK(s->getConstantAttenuation() == 1.0f);
        CHECK(s->getLinearAttenuation() == 0.5f);
        CHECK(s->getQuadraticAttenuation() == 0.25f);
        CHECK(s->getSpotExponent() == 12.0f);
        CHECK(s->getScope() == (6 & 3)); // the light's scope ANDed with its node's (§3.10)
        Light* p = lightNamed(*r.world, "p");
        REQUIRE(p);
        CHECK(p->getScope() == -1);
        CHECK(p->getQuadraticAttenuation() == 1.0f); // the default mapping's (0, 0, 1)
    }
    SECTION("a light with mode AMBIENT drops the implicit ambient (§3.2)") {
        ext(doc["extensions"]["KHR_lights_punctual"]["lights"][0]) = {{"mode", "AMBIENT"}};
        auto r = load(doc, "lights_ambient");
        CHECK_FALSE(lightNamed(*r.world, "ambient"));
        Light* p = lightNamed(*r.world, "p");
        REQUIRE(p);
        CHECK(p->getMode() == Light::AMBIENT);
        CHECK(p->getColor() == glm::vec3(0.3f));
    }
}

TEST_CASE("GltfM3g: node alpha factor, enables and scope", "[loaders][gltf][m3g]") {
    json doc = quad();
    // node 2: a child of the quad node carrying a second quad
    doc["nodes"].push_back({{"mesh", 0}, {"name", "child"}});
    doc["nodes"][0]["children"] = {2};
    ext(doc["nodes"][0]) = {{"alphaFactor", 0.5}, {"pickingEnabled", false}, {"scope", 5}};
    auto r = load(doc, "node_ext");
    auto c = collect(*r.world);
    REQUIRE(c.meshes.size() == 2);
    auto* group = c.meshes[0]->getParent();
    CHECK(group->getAlphaFactor() == 0.5f);
    CHECK_FALSE(group->isPickingEnabled());
    CHECK(group->isRenderingEnabled());
    CHECK(c.meshes[0]->getScope() == 5);
    CHECK(c.meshes[1]->getScope() == -1); // not inherited (§3.10)
}

TEST_CASE("GltfM3g: renderingEnabled false hides meshes, keeps the camera below usable (§3.9)",
          "[loaders][gltf][m3g][render]") {
    json doc = quad({0, 1, 0, 1});
    // node 2: a hidden group holding the camera (node 1) and a second, red quad in front
    doc["materials"].push_back(doc["materials"][0]);
    doc["materials"][1]["pbrMetallicRoughness"]["baseColorFactor"] = {1, 0, 0, 1};
    doc["meshes"].push_back(doc["meshes"][0]);
    doc["meshes"][1]["primitives"][0]["material"] = 1;
    doc["nodes"].push_back({{"children", {1, 3}}});
    doc["nodes"].push_back({{"mesh", 1}, {"translation", {0, 0, 1}}});
    doc["scenes"][0]["nodes"] = {0, 2};
    SECTION("TESSERA_m3g renderingEnabled") { ext(doc["nodes"][2]) = {{"renderingEnabled", false}}; }
    SECTION("KHR_node_visibility visible: false") {
        doc["nodes"][2]["extensions"]["KHR_node_visibility"] = {{"visible", false}};
        doc["extensionsRequired"] = {"KHR_node_visibility"};
    }
    auto r = load(doc, "hidden");
    REQUIRE(r.world->getActiveCamera());
    CHECK(pixel(render(*r.world), 4, 4) == std::array<int, 4>{0, 255, 0, 255});
}

TEST_CASE("GltfM3g: projector, bumpLight and rendered cube maps refer to nodes (§3.3)", "[loaders][gltf][m3g]") {
    json doc = quad();
    const int t = addImage(doc, "proj2x2", Image2D::RGB, 2, 2, std::vector<std::uint8_t>(12, 9));
    doc["extensions"]["KHR_lights_punctual"]["lights"] = {{{"type", "directional"}}};
    doc["nodes"].push_back({{"name", "lamp"}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
    doc["scenes"][0]["nodes"].push_back(2);
    ext(doc)["cubeMaps"] = {{{"render", {{"node", 0}, {"size", 16}, {"near", 0.25}, {"far", 40}}}}};
    ext(doc["materials"][0])["textures"] = {{{"texture", {{"index", t}}}, {"projector", {{"node", 1}}}},
                                            {{"texture", {{"index", t}}}, {"bumpLight", {{"node", 2}}}},
                                            {{"cubeMap", 0}, {"coordinates", "REFLECTION_MAP"}}};
    auto r = load(doc, "node_refs");
    auto app = quadAppearance(r);
    REQUIRE(app->getTexture(0));
    REQUIRE(app->getTexture(0)->getProjector());
    CHECK(app->getTexture(0)->getProjector()->getName() == "cam");
    REQUIRE(app->getTexture(1));
    REQUIRE(app->getTexture(1)->getBumpLight());
    CHECK(app->getTexture(1)->getBumpLight()->getName() == "lamp");
    auto cube = std::dynamic_pointer_cast<TextureCube>(app->getTexture(2));
    REQUIRE(cube);
    auto c = collect(*r.world);
    CHECK(cube->getRenderViewpoint() == c.meshes.at(0)->getParent()); // node 0's Group
    CHECK(cube->getSize() == 16);
    CHECK(cube->getRenderNear() == 0.25f);
    CHECK(cube->getRenderFar() == 40.0f);
}

TEST_CASE("GltfM3g: glTF TANGENT becomes the vertex buffer's tangents", "[loaders][gltf][m3g]") {
    json doc = quad();
    // bytes 0..63 of quad.bin read as four VEC4: the positions and the first normals
    doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 64}});
    doc["accessors"].push_back({{"bufferView", 4}, {"componentType", 5126}, {"count", 4}, {"type", "VEC4"}});
    doc["meshes"][0]["primitives"][0]["attributes"]["TANGENT"] = 4;
    auto r = load(doc, "tangents");
    auto vb = collect(*r.world).meshes.at(0)->getVertexBuffer();
    REQUIRE(vb->getTangents());
    // positions (-1, -1, 0), (1, -1, 0), (1, 1, 0) → (-1, -1, 0, 1), (-1, 0, 1, 1)
    CHECK(vb->getTangents()->getFloat(0, 0) == -1.0f);
    CHECK(vb->getTangents()->getFloat(0, 3) == 1.0f);
    CHECK(vb->getTangents()->getFloat(1, 1) == 0.0f);
    CHECK(vb->getTangents()->getFloat(1, 2) == 1.0f);
}
