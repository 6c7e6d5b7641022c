// BumpLightTest: Texture::setBumpLight — dot3 bump lighting (GLTF-MAPPING.md §2
// `bumpLight`): every vertex's primary colour becomes 0.5·L + 0.5, L the unit
// tangent-space direction to the light, and a DOT3_RGB combiner then computes
// 4·Σ(n − ½)(c − ½) with the normal-map texel n. Expected values are worked out
// here from the light's and the mesh's transforms with glm, and the tangent
// frame (T, w·(N × T), N) written out by hand.
#include "SceneBuilders.h"

#include <engine/Light.h>
#include <engine/Texture2D.h>

#include <catch2/catch.hpp>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

using namespace tessera;
using tessera::test::pixelAt;
using tessera::test::square;

namespace {

struct ColorRecorder : DrawRecorder {
    std::vector<std::vector<float>> colors; // per draw, RGBA per vertex
    void onDraw(const DrawRecord& r) override {
        const rast::VertexInput& in = r.command->vertices;
        std::vector<float> c;
        if (in.color.data)
            for (int v = 0; v < in.vertexCount; ++v)
                for (int k = 0; k < 4; ++k)
                    c.push_back(k < in.color.components ? in.color.data[v * in.color.components + k] : 1.0f);
        colors.push_back(std::move(c));
    }
};

struct Scene {
    Ref<World> world = std::make_shared<World>();
    Ref<Camera> camera = std::make_shared<Camera>();
    Ref<Light> light = std::make_shared<Light>();
    Ref<Mesh> quad;
    Ref<Texture2D> normalMap;
};

const std::array<std::uint8_t, 3> NORMAL_TEXEL = {160, 110, 230}; // n ≈ (0.25, −0.14, 0.80)

/// The camera at the origin looking down −z; a 2×2 quad at z = −3 (normal +z),
/// turned 30° about z, texture coordinates (0,0) (1,0) (1,1) (0,1) at its corners
/// (−1,−1) (1,−1) (1,1) (−1,1); unit 0 a uniform normal map with DOT3_RGB of
/// (TEXTURE, PRIMARY); a directional light turned by `lightTurn`.
Scene makeScene() {
    Scene s;
    s.camera->setPerspective(60.0f, 1.0f, 0.5f, 50.0f);
    s.world->addChild(s.camera);
    s.world->setActiveCamera(s.camera.get());
    s.light->setMode(Light::DIRECTIONAL);
    s.light->setOrientation(35.0f, {1, 1, 0});
    s.world->addChild(s.light);
    s.quad = square(3.0f, {1, 1, 1});
    s.quad->setOrientation(30.0f, {0, 0, 1});
    auto tc = std::make_shared<VertexArray>(4, 2, VertexArray::FLOAT);
    const float uv[] = {0, 0, 1, 0, 1, 1, 0, 1};
    tc->set(0, 4, std::span<const float>(uv));
    s.quad->getVertexBuffer()->setTexCoords(0, tc);
    std::vector<std::uint8_t> px;
    for (int i = 0; i < 16; ++i) px.insert(px.end(), NORMAL_TEXEL.begin(), NORMAL_TEXEL.end());
    s.normalMap = std::make_shared<Texture2D>(std::make_shared<Image2D>(Image2D::RGB, 4, 4, px));
    s.normalMap->setMinMagFilter(Texture::FILTER_NEAREST, Texture::FILTER_NEAREST);
    auto combiner = std::make_shared<TextureCombiner>();
    combiner->setFunctions(TextureCombiner::DOT3_RGB, TextureCombiner::REPLACE);
    combiner->setColorSource(0, TextureCombiner::TEXTURE);
    combiner->setColorSource(1, TextureCombiner::PRIMARY);
    combiner->setAlphaSource(0, TextureCombiner::PRIMARY);
    s.normalMap->setCombiner(combiner);
    s.normalMap->setBumpLight(s.light.get());
    s.quad->getAppearance(0)->setTexture(0, s.normalMap);
    s.world->addChild(s.quad);
    return s;
}

/// Towards the light in world space: the light shines along its −Z axis.
glm::vec3 towardsLight(const Light& l) { return glm::normalize(glm::vec3(l.getWorldTransform() * glm::vec4(0, 0, 1, 0))); }

/// The expected vertex colour for tangent frame (t, b, n) in object space and the
/// mesh's object-to-world rotation.
glm::vec3 encoded(const glm::vec3& toLightWorld, const glm::mat4& objectToWorld, glm::vec3 t, glm::vec3 b, glm::vec3 n) {
    const glm::vec3 l = glm::normalize(glm::vec3(glm::inverse(objectToWorld) * glm::vec4(toLightWorld, 0.0f)));
    return 0.5f * glm::vec3(glm::dot(l, t), glm::dot(l, b), glm::dot(l, n)) + 0.5f;
}

std::vector<std::vector<float>> recordColors(World& world, RenderStats* stats = nullptr) {
    ColorRecorder rec;
    Image2D img(Image2D::RGBA, 16, 16);
    Graphics3D g3d(0);
    g3d.setRecorder(&rec);
    g3d.bindTarget(img);
    g3d.render(world);
    if (stats) *stats = g3d.getStats();
    return rec.colors;
}

void requireColors(const std::vector<float>& c, const glm::vec3& expected) {
    REQUIRE(c.size() == 16);
    for (int v = 0; v < 4; ++v) {
        for (int k = 0; k < 3; ++k) CHECK(c[static_cast<std::size_t>(v * 4 + k)] == Approx(expected[k]).margin(1e-5));
        CHECK(c[static_cast<std::size_t>(v * 4 + 3)] == 1.0f);
    }
}

} // namespace

TEST_CASE("BumpLight: vertex colours are 0.5·L + 0.5 in the frame derived from texture coordinates", "[render][texturing]") {
    Scene s = makeScene();
    const glm::mat4 objectToWorld =
        glm::rotate(glm::translate(glm::mat4(1.0f), {0, 0, 0}), glm::radians(30.0f), glm::vec3(0, 0, 1));
    // ∂p/∂s = +x, ∂p/∂t = +y on this quad: T = x, B = N × T = y, N = z.
    const glm::vec3 expected = encoded(towardsLight(*s.light), objectToWorld, {1, 0, 0}, {0, 1, 0}, {0, 0, 1});
    const auto colors = recordColors(*s.world);
    REQUIRE(colors.size() == 1);
    requireColors(colors[0], expected);
}

TEST_CASE("BumpLight: explicit tangents with handedness −1, and OMNI lights per vertex", "[render][texturing]") {
    Scene s = makeScene();
    // T = +y, w = −1: B = −(N × T) = −(z × y) = +x.
    auto tangents = std::make_shared<VertexArray>(4, 4, VertexArray::FLOAT);
    const float t[] = {0, 1, 0, -1, 0, 1, 0, -1, 0, 1, 0, -1, 0, 1, 0, -1};
    tangents->set(0, 4, std::span<const float>(t));
    s.quad->getVertexBuffer()->setTangents(tangents);
    const glm::mat4 objectToWorld = glm::rotate(glm::mat4(1.0f), glm::radians(30.0f), glm::vec3(0, 0, 1));
    requireColors(recordColors(*s.world)[0],
                  encoded(towardsLight(*s.light), objectToWorld, {0, 1, 0}, {1, 0, 0}, {0, 0, 1}));

    // An OMNI light at (2, 1, 0): L from each vertex to it.
    s.light->setMode(Light::OMNI);
    s.light->setTranslation({2, 1, 0});
    const auto c = recordColors(*s.world)[0];
    const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (int v = 0; v < 4; ++v) {
        const glm::vec3 p(objectToWorld * glm::vec4(corners[v][0], corners[v][1], -3, 1));
        const glm::vec3 e = encoded(glm::vec3(2, 1, 0) - p, objectToWorld, {0, 1, 0}, {1, 0, 0}, {0, 0, 1});
        for (int k = 0; k < 3; ++k) CHECK(c[static_cast<std::size_t>(v * 4 + k)] == Approx(e[k]).margin(1e-5));
    }
    CHECK_THROWS_WITH(s.quad->getVertexBuffer()->setTangents(std::make_shared<VertexArray>(4, 3, VertexArray::FLOAT)),
                      "VertexBuffer::setTangents(): tangents need 4 components, not 3");
}

TEST_CASE("BumpLight: the DOT3 combiner's pixel is 4·Σ(n − ½)(c − ½)", "[render][texturing]") {
    Scene s = makeScene();
    const glm::mat4 objectToWorld = glm::rotate(glm::mat4(1.0f), glm::radians(30.0f), glm::vec3(0, 0, 1));
    const glm::vec3 c = encoded(towardsLight(*s.light), objectToWorld, {1, 0, 0}, {0, 1, 0}, {0, 0, 1});
    float dot = 0.0f;
    for (int k = 0; k < 3; ++k) dot += (NORMAL_TEXEL[static_cast<std::size_t>(k)] / 255.0f - 0.5f) * (c[k] - 0.5f);
    const int expected = int(std::lround(std::clamp(4.0f * dot, 0.0f, 1.0f) * 255.0f));
    REQUIRE(expected > 60); // a lit, non-saturated value: the test can tell a wrong L
    REQUIRE(expected < 250);
    Image2D img(Image2D::RGBA, 16, 16);
    Graphics3D g3d(0);
    g3d.bindTarget(img);
    g3d.render(*s.world);
    for (int k = 0; k < 3; ++k) CHECK(std::abs(pixelAt(img, 8, 8)[static_cast<std::size_t>(k)] - expected) <= 1);
}

TEST_CASE("BumpLight: colours are recomputed only when the light, the mesh or its vertices change", "[render][texturing]") {
    Scene s = makeScene();
    ColorRecorder rec;
    Image2D img(Image2D::RGBA, 16, 16);
    Graphics3D g3d(0);
    g3d.setRecorder(&rec);
    g3d.bindTarget(img);
    auto frame = [&] {
        g3d.render(*s.world);
        return g3d.getStats().bumpColorsComputed;
    };
    CHECK(frame() == 1);
    CHECK(frame() == 0);
    s.camera->setTranslation({0.2f, 0.1f, 0.5f}); // the view alone: the same tangent-space light
    CHECK(frame() == 0);
    s.light->setOrientation(10.0f, {0, 1, 0});
    CHECK(frame() == 1);
    s.quad->setOrientation(20.0f, {0, 0, 1});
    CHECK(frame() == 1);
    s.quad->getVertexBuffer()->setDefaultColor({1, 1, 1, 0.5f}); // alpha comes from it
    CHECK(frame() == 1);
    CHECK(rec.colors.back()[3] == 0.5f);
    CHECK(frame() == 0);
    // Without a bump light the vertex colours are the buffer's again.
    s.normalMap->setBumpLight(nullptr);
    CHECK(frame() == 0);
    CHECK(rec.colors.back().empty()); // no colour array: the default colour (a uniform)
}
