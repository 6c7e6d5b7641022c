// ProjectorTest: Texture::setProjector — projective texturing with the matrix
// T = B·P·M_we·M_ow (GLTF-MAPPING.md §2 `projector`, §3.5; the book's eq. 3.8).
// A projector camera looks obliquely down at a floor seen from above by an
// orthographic camera; the colour of each pixel is predicted from T written out
// here with glm (GL's perspective matrix, the bias, the projector's and the
// floor's transforms built independently of the engine), including the region
// behind the projector (q ≤ 0), which must be black.
#include "SceneBuilders.h"

#include <engine/Texture2D.h>

#include <catch2/catch.hpp>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

using namespace tessera;
using tessera::test::pixelAt;

namespace {

constexpr int SIZE = 64;
constexpr float VIEW = 8.0f; // the orthographic camera sees x, z ∈ [−4, 4]

/// 2×2 texels, row 0 first: red, green / blue, white.
Ref<Texture2D> fourTexels() {
    auto img = std::make_shared<Image2D>(Image2D::RGB, 2, 2,
                                         std::vector<std::uint8_t>{255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255});
    auto t = std::make_shared<Texture2D>(img);
    t->setMinMagFilter(Texture::FILTER_NEAREST, Texture::FILTER_NEAREST);
    t->setWrapping(Texture::WRAP_CLAMP, Texture::WRAP_CLAMP);
    t->setBlending(Texture::FUNC_MODULATE);
    return t;
}

/// A white 20×20 floor in the object's y = 0 plane, unlit, both sides drawn.
Ref<Mesh> floorMesh() {
    const std::vector<float> pos = {-10, 0, 10, 10, 0, 10, 10, 0, -10, -10, 0, -10};
    auto positions = std::make_shared<VertexArray>(4, 3, VertexArray::FLOAT);
    positions->set(0, 4, std::span<const float>(pos));
    auto vb = std::make_shared<VertexBuffer>();
    vb->setPositions(positions);
    auto app = std::make_shared<Appearance>();
    auto pm = std::make_shared<PolygonMode>();
    pm->setCulling(PolygonMode::CULL_NONE);
    app->setPolygonMode(pm);
    return std::make_shared<Mesh>(vb, std::vector<Ref<IndexBuffer>>{std::make_shared<IndexBuffer>(
                                          std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3})},
                                  std::vector<Ref<Appearance>>{app});
}

struct Scene {
    Ref<World> world = std::make_shared<World>();
    Ref<Camera> projector = std::make_shared<Camera>();
    Ref<Mesh> floor = floorMesh();
    Ref<Texture2D> texture = fourTexels();
};

Scene makeScene() {
    Scene s;
    // Top view: from y = 10 looking down −y, screen up = −z (rotation −90° about x).
    auto eye = std::make_shared<Camera>();
    eye->setParallel(VIEW, 1.0f, 1.0f, 20.0f);
    eye->setTranslation({0, 10, 0});
    eye->setOrientation(-90.0f, {1, 0, 0});
    s.world->addChild(eye);
    s.world->setActiveCamera(eye.get());
    // The projector: at (0, 2, 1), tilted 40° down from −z, 60° wide, aspect 1.
    s.projector->setPerspective(60.0f, 1.0f, 1.0f, 20.0f);
    s.projector->setTranslation({0, 2, 1});
    s.projector->setOrientation(-40.0f, {1, 0, 0});
    s.world->addChild(s.projector);
    // The floor: moved and turned, so that M_ow matters.
    s.floor->setTranslation({1, 0, 0.5f});
    s.floor->setOrientation(30.0f, {0, 1, 0});
    s.world->addChild(s.floor);
    s.texture->setProjector(s.projector.get());
    s.floor->getAppearance(0)->setTexture(0, s.texture);
    return s;
}

Image2D render(World& world, RenderStats* stats = nullptr) {
    Image2D img(Image2D::RGB, SIZE, SIZE);
    Graphics3D g3d(0);
    g3d.bindTarget(img, true);
    g3d.render(world);
    if (stats) *stats = g3d.getStats();
    g3d.releaseTarget();
    return img;
}

/// The floor's world point under pixel (px, py) of the top view.
glm::vec3 worldAt(int px, int py) {
    return {(float(px) + 0.5f) / SIZE * VIEW - VIEW / 2, 0.0f, (float(py) + 0.5f) / SIZE * VIEW - VIEW / 2};
}

} // namespace

TEST_CASE("Projector: each pixel shows the texel T = B·P·M_we·M_ow maps it to, black behind", "[render][texturing]") {
    Scene s = makeScene();
    // The expectation, independently: B maps [−1, 1] to [0, 1]; P is GL's
    // perspective (gluPerspective, as M3G's PERSPECTIVE); M_we the inverse of the
    // projector's translate·rotate; M_ow the floor's.
    const glm::mat4 bias = glm::translate(glm::mat4(1.0f), glm::vec3(0.5f)) * glm::scale(glm::mat4(1.0f), glm::vec3(0.5f));
    const glm::mat4 P = glm::perspective(glm::radians(60.0f), 1.0f, 1.0f, 20.0f);
    const glm::mat4 projectorToWorld =
        glm::rotate(glm::translate(glm::mat4(1.0f), {0, 2, 1}), glm::radians(-40.0f), glm::vec3(1, 0, 0));
    const glm::mat4 objectToWorld =
        glm::rotate(glm::translate(glm::mat4(1.0f), {1, 0, 0.5f}), glm::radians(30.0f), glm::vec3(0, 1, 0));
    const glm::mat4 T = bias * P * glm::inverse(projectorToWorld) * objectToWorld;
    const std::array<std::array<int, 4>, 4> texel = {
        {{255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255}, {255, 255, 255, 255}}};

    RenderStats stats;
    const Image2D img = render(*s.world, &stats);
    int checked = 0, black = 0, mismatches = 0;
    std::array<int, 4> seen{};
    for (int py = 0; py < SIZE; ++py)
        for (int px = 0; px < SIZE; ++px) {
            const glm::vec4 object = glm::inverse(objectToWorld) * glm::vec4(worldAt(px, py), 1.0f);
            const glm::vec4 c = T * object;
            std::array<int, 4> expected{0, 0, 0, 255};
            if (std::fabs(c.w) < 0.05f) continue; // too near the projector's plane to call
            if (c.w > 0.0f) {
                const float u = std::clamp(c.x / c.w, 0.0f, 0.999f) * 2.0f, v = std::clamp(c.y / c.w, 0.0f, 0.999f) * 2.0f;
                if (std::fabs(u - 1.0f) < 0.05f || std::fabs(v - 1.0f) < 0.05f) continue; // on a texel edge
                const int i = int(v) * 2 + int(u);
                expected = texel[static_cast<std::size_t>(i)];
                ++seen[static_cast<std::size_t>(i)];
            } else {
                ++black;
            }
            ++checked;
            if (pixelAt(img, px, py) != expected) ++mismatches;
        }
    CHECK(mismatches == 0);
    CHECK(checked > SIZE * SIZE * 3 / 4);
    CHECK(black > 200); // the floor behind the projector (z > 2.68) is in view
    for (int n : seen) CHECK(n > 50);
    // The projective clip is the rasterizer's: its stage is named in the program.
    REQUIRE(stats.programs.size() == 1);
    CHECK(stats.programs[0].stages.find("texture0:qclip:modulate") != std::string::npos);

    // The texture's own transform is ignored while a projector is set…
    s.texture->setTranslation({0.3f, 0.2f, 0});
    s.texture->setScale({2, 2, 2});
    CHECK(render(*s.world).pixels() == img.pixels());
    // …and applies again without one (then the coordinates are missing: no texture).
    s.texture->setProjector(nullptr);
    const Image2D off = render(*s.world);
    CHECK(pixelAt(off, 10, 60) == std::array<int, 4>{255, 255, 255, 255});
}

TEST_CASE("Projector: moving the projector or the mesh changes the picture per frame", "[render][texturing]") {
    Scene s = makeScene();
    const Image2D before = render(*s.world);
    s.projector->setTranslation({0.5f, 2, 1});
    const Image2D moved = render(*s.world);
    CHECK(moved.pixels() != before.pixels());
    // Moving the floor under a fixed projector along its own plane leaves the
    // projected picture where it was (T follows M_ow), so pixels stay the same.
    s.projector->setTranslation({0, 2, 1});
    s.floor->setTranslation({1.5f, 0, 0.5f});
    CHECK(render(*s.world).pixels() == before.pixels());
}

TEST_CASE("Projector: a reference, kept by duplicate(), listed by getReferences()", "[engine][texturing]") {
    Scene s = makeScene();
    CHECK(s.texture->getProjector() == s.projector.get());
    const auto refs = s.texture->getReferences();
    CHECK(std::find(refs.begin(), refs.end(), s.projector.get()) != refs.end());
    const Ref<Texture2D> copy = duplicate(*s.texture);
    CHECK(copy->getProjector() == s.projector.get()); // the camera lies outside the duplicated texture
    // The graph now has a cycle (world → floor → texture → projector in the world):
    // find() still ends.
    s.projector->setUserID(42);
    CHECK(s.world->find(42) == s.projector.get());
    CHECK(s.world->find(43) == nullptr);
}
