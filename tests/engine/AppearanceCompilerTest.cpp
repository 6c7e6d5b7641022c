// AppearanceCompiler: M3G components → GLES pipeline state.
#include "render/AppearanceCompiler.h"

#include <engine/World.h>

#include <catch2/catch.hpp>

using namespace tessera;
using rast::BlendFactor;

namespace {
render::CompiledAppearance compile(const Appearance& a) {
    render::GeometryCache cache;
    return render::compileAppearance(a, {}, nullptr, RenderQuality{}, cache);
}
} // namespace

TEST_CASE("AppearanceCompiler: defaults are M3G's", "[engine][appearance]") {
    Appearance a;
    const auto c = compile(a);
    REQUIRE_FALSE(c.state.lighting);          // no Material: unlit
    REQUIRE_FALSE(c.state.blend.enabled);     // REPLACE
    REQUIRE(c.state.cull == rast::CullMode::Back);
    REQUIRE(c.state.frontFace == rast::FrontFace::CCW);
    REQUIRE(c.state.depthTest);
    REQUIRE(c.state.depthWrite);
    REQUIRE(c.state.depthFunc == rast::CompareFunc::LEqual);
    REQUIRE(c.state.alphaFunc == rast::CompareFunc::Always);
    REQUIRE(c.state.fog == rast::FogMode::None);
    for (const auto& u : c.state.textureUnits) REQUIRE_FALSE(u.enabled);
}

TEST_CASE("AppearanceCompiler: blending presets as GLES factors", "[engine][appearance]") {
    struct Row { CompositingMode::Blending preset; BlendFactor src, dst; };
    const Row rows[] = {
        {CompositingMode::ALPHA, BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha},
        {CompositingMode::ALPHA_ADD, BlendFactor::SrcAlpha, BlendFactor::One},
        {CompositingMode::MODULATE, BlendFactor::DstColor, BlendFactor::Zero},
        {CompositingMode::MODULATE_X2, BlendFactor::DstColor, BlendFactor::SrcColor},
        {CompositingMode::ADD, BlendFactor::One, BlendFactor::One},
        {CompositingMode::ALPHA_PREMULTIPLIED, BlendFactor::One, BlendFactor::OneMinusSrcAlpha},
        {CompositingMode::ALPHA_DARKEN, BlendFactor::Zero, BlendFactor::OneMinusSrcAlpha},
        {CompositingMode::MODULATE_INV, BlendFactor::Zero, BlendFactor::OneMinusSrcColor},
    };
    for (const Row& r : rows) {
        Appearance a;
        auto cm = std::make_shared<CompositingMode>();
        cm->setBlending(r.preset);
        a.setCompositingMode(cm);
        const auto c = compile(a);
        INFO("preset " << int(r.preset));
        REQUIRE(c.state.blend.enabled);
        REQUIRE(c.state.blend.srcColor == r.src);
        REQUIRE(c.state.blend.dstColor == r.dst);
        REQUIRE(c.state.blend.srcAlpha == r.src);
        REQUIRE(c.state.blend.dstAlpha == r.dst);
    }
}

TEST_CASE("AppearanceCompiler: alpha threshold is a GEQUAL test, 0 is none", "[engine][appearance]") {
    Appearance a;
    auto cm = std::make_shared<CompositingMode>();
    a.setCompositingMode(cm);
    cm->setAlphaThreshold(0.5f);
    auto c = compile(a);
    REQUIRE(c.state.alphaFunc == rast::CompareFunc::GEqual);
    REQUIRE(c.uniforms.alphaRef == 0.5f);
    cm->setAlphaThreshold(0.0f);
    c = compile(a);
    REQUIRE(c.state.alphaFunc == rast::CompareFunc::Always);
}

TEST_CASE("AppearanceCompiler: write masks, depth and polygon mode", "[engine][appearance]") {
    Appearance a;
    auto cm = std::make_shared<CompositingMode>();
    cm->setAlphaWriteEnable(false);
    cm->setDepthTestEnable(false);
    cm->setDepthFunc(CompositingMode::GREATER);
    a.setCompositingMode(cm);
    auto pm = std::make_shared<PolygonMode>();
    pm->setCulling(PolygonMode::CULL_NONE);
    pm->setWinding(PolygonMode::WINDING_CW);
    pm->setShading(PolygonMode::SHADE_FLAT);
    a.setPolygonMode(pm);
    const auto c = compile(a);
    REQUIRE(c.state.colorWriteMask == std::array<bool, 4>{true, true, true, false});
    REQUIRE_FALSE(c.state.depthTest);
    REQUIRE(c.state.depthWrite); // M3G: depth test off still writes depth
    REQUIRE(c.state.depthFunc == rast::CompareFunc::Greater);
    REQUIRE(c.state.cull == rast::CullMode::None);
    REQUIRE(c.state.frontFace == rast::FrontFace::CW);
    REQUIRE(c.state.shadeModel == rast::ShadeModel::Flat);
}

TEST_CASE("AppearanceCompiler: material and texture unit", "[engine][appearance]") {
    Appearance a;
    auto m = std::make_shared<Material>();
    m->setColor(Material::DIFFUSE, {0.5f, 0.25f, 1.0f, 0.75f});
    m->setShininess(12.0f);
    m->setVertexColorTrackingEnable(true);
    a.setMaterial(m);
    auto img = std::make_shared<Image2D>(Image2D::LUMINANCE, 4, 2);
    auto t = std::make_shared<Texture2D>(img);
    t->setMinMagFilter(Texture2D::FILTER_NEAREST, Texture2D::FILTER_NEAREST);
    t->setWrapping(Texture2D::WRAP_CLAMP, Texture2D::WRAP_MIRROR);
    t->setBlending(Texture2D::FUNC_ADD);
    t->setTranslation({0.5f, 0.0f, 0.0f});
    t->setCoordinateSet(1);
    a.setTexture(0, t);
    const auto c = compile(a);
    REQUIRE(c.state.lighting);
    REQUIRE(c.state.colorMaterial);
    REQUIRE(c.uniforms.material.diffuse == rast::Vec4{0.5f, 0.25f, 1.0f, 0.75f});
    REQUIRE(c.uniforms.material.shininess == 12.0f);
    REQUIRE(c.uniforms.lightModelAmbient == rast::Vec4{0, 0, 0, 1}); // M3G: ambient comes from AMBIENT lights
    const auto& u = c.state.textureUnits[0];
    REQUIRE(u.enabled);
    REQUIRE(u.envMode == rast::TexEnvMode::Add);
    REQUIRE(u.minFilter == rast::TexFilter::Nearest);
    REQUIRE(u.wrapS == rast::TexWrap::ClampToEdge);
    REQUIRE(u.wrapT == rast::TexWrap::MirroredRepeat);
    REQUIRE(c.coordSet[0] == 1);
    REQUIRE(c.uniforms.textureMatrices[0][12] == 0.5f); // translation in column 3
    REQUIRE(c.uniforms.textures[0]->format() == rast::TextureFormat::Luminance);
    REQUIRE(c.uniforms.textures[0]->levelCount() == 1); // NEAREST: no mipmaps needed
}

TEST_CASE("AppearanceCompiler: AMBIENT lights sum into the light-model ambient", "[engine][appearance]") {
    // Nine directional lights and two ambient ones, the ambient ones last (as the
    // glTF importer adds its implicit ambient): the first 8 directional lights take
    // the GL slots, the ambient ones are still applied.
    World world;
    for (int i = 0; i < 9; ++i) world.addChild(std::make_shared<Light>());
    for (float a : {0.2f, 0.1f}) {
        auto l = std::make_shared<Light>();
        l->setMode(Light::AMBIENT);
        l->setColor(glm::vec3(a));
        l->setIntensity(2.0f);
        world.addChild(l);
    }
    const auto collected = render::collectLights(world, glm::mat4(1.0f));
    REQUIRE(collected.size() == 10);
    std::vector<const render::CollectedLight*> lights;
    for (const auto& l : collected) lights.push_back(&l);

    Appearance a;
    a.setMaterial(std::make_shared<Material>());
    render::GeometryCache cache;
    const auto c = render::compileAppearance(a, lights, nullptr, RenderQuality{}, cache);
    REQUIRE(c.state.lightCount == 8);
    REQUIRE(c.uniforms.lightModelAmbient[0] == Approx(0.6f));
    REQUIRE(c.uniforms.lightModelAmbient[1] == Approx(0.6f));
    REQUIRE(c.uniforms.lightModelAmbient[2] == Approx(0.6f));
    // A directional light shines along its −Z: GL's position points back at it.
    REQUIRE(c.uniforms.lights[0].position == rast::Vec4{0, 0, 1, 0});
    REQUIRE(c.uniforms.lights[0].ambient == rast::Vec4{0, 0, 0, 1});
    REQUIRE(c.uniforms.lights[0].diffuse == rast::Vec4{1, 1, 1, 1});
}
