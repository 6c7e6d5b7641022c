// PointsLinesTest: IndexBuffer::LINES and POINTS through Graphics3D, pixel for
// pixel. A parallel camera maps one unit to one pixel of a 32×32 target, so the
// expected fragments follow from GLES 1.1's rules written out here: a 1-pixel
// point at window (xw, yw) lights pixel (⌊xw⌋, ⌊yw⌋) (§3.3); a 1-pixel line lights
// the pixels whose diamond |x − xc| + |y − yc| < ½ it leaves, i.e. not the pixel
// holding its end point (§3.4.1). Picking ignores points and lines.
#include "SceneBuilders.h"

#include <engine/Group.h>
#include <engine/RayIntersection.h>
#include <engine/World.h>

#include <catch2/catch.hpp>

#include <set>

using namespace tessera;
using tessera::test::pixelAt;

namespace {

constexpr int N = 32;

/// Window coordinates (origin bottom-left, one unit per pixel) → world, z = 0,
/// for a camera at (0, 0, 10) with a 32-unit parallel view.
std::vector<float> toWorld(std::initializer_list<glm::vec2> window) {
    std::vector<float> out;
    for (const glm::vec2& w : window) out.insert(out.end(), {w.x - 16.0f, w.y - 16.0f, 0.0f});
    return out;
}

struct Scene {
    Ref<World> world;
    Ref<Camera> camera;
    Ref<Mesh> mesh;
};

/// One Mesh, two submeshes over one VertexBuffer (unlit: no Material, colour from
/// the default colour, red): LINES {0, 1, 2, 3} and POINTS {4, 5, 6}.
Scene makeScene() {
    // Vertices 0–1: a horizontal segment at yw = 10.5 from xw = 2.25 to 12.25;
    // 2–3: a vertical one at xw = 20.5 from yw = 3.25 to 9.25; 4–6: points.
    const auto pos = toWorld({{2.25f, 10.5f}, {12.25f, 10.5f}, {20.5f, 3.25f}, {20.5f, 9.25f},
                              {5.5f, 20.5f}, {25.75f, 25.25f}, {1.5f, 28.5f}});
    auto positions = std::make_shared<VertexArray>(7, 3, VertexArray::FLOAT);
    positions->set(0, 7, std::span<const float>(pos));
    auto vb = std::make_shared<VertexBuffer>();
    vb->setPositions(positions, 1.0f);
    vb->setDefaultColor({1.0f, 0.0f, 0.0f, 1.0f});
    auto lines = std::make_shared<IndexBuffer>(IndexBuffer::LINES, std::vector<std::uint32_t>{0, 1, 2, 3});
    auto points = std::make_shared<IndexBuffer>(IndexBuffer::POINTS, std::vector<std::uint32_t>{4, 5, 6});
    Scene s;
    s.mesh = std::make_shared<Mesh>(vb, std::vector<Ref<IndexBuffer>>{lines, points},
                                    std::vector<Ref<Appearance>>{std::make_shared<Appearance>(),
                                                                 std::make_shared<Appearance>()});
    s.camera = std::make_shared<Camera>();
    s.camera->setParallel(float(N), 1.0f, 0.5f, 50.0f);
    s.camera->setTranslation({0, 0, 10});
    s.world = std::make_shared<World>();
    s.world->addChild(s.camera);
    s.world->setActiveCamera(s.camera.get());
    s.world->addChild(s.mesh);
    return s;
}

} // namespace

TEST_CASE("PointsLines: LINES and POINTS submeshes light exactly GL's pixels", "[render][primitives]") {
    Scene s = makeScene();
    Image2D image(Image2D::RGBA, N, N);
    Graphics3D g3d(0);
    g3d.bindTarget(image);
    g3d.render(*s.world);
    g3d.releaseTarget();

    // Expected fragments in window coordinates (x, y from the bottom).
    std::set<std::pair<int, int>> expected;
    for (int x = 2; x <= 11; ++x) expected.insert({x, 10}); // leaves diamonds 2…11, ends inside 12's
    for (int y = 3; y <= 8; ++y) expected.insert({20, y});  // leaves 3…8, ends inside 9's
    expected.insert({5, 20});
    expected.insert({25, 25});
    expected.insert({1, 28});

    const auto background = pixelAt(image, 31, 0);
    int lit = 0;
    for (int row = 0; row < N; ++row)
        for (int x = 0; x < N; ++x) {
            const int y = N - 1 - row; // image rows run top-down
            const auto p = pixelAt(image, x, row);
            INFO("window pixel (" << x << ", " << y << ")");
            if (expected.count({x, y})) {
                CHECK(p == std::array<int, 4>{255, 0, 0, 255});
                ++lit;
            } else {
                CHECK(p == background);
            }
        }
    CHECK(lit == int(expected.size()));
    CHECK(background != std::array<int, 4>{255, 0, 0, 255});
}

TEST_CASE("PointsLines: the primitive type and its index checks", "[render][primitives]") {
    CHECK(IndexBuffer(std::vector<std::uint32_t>{0, 1, 2}).getPrimitiveType() == IndexBuffer::TRIANGLES);
    CHECK(IndexBuffer(IndexBuffer::POINTS, {0, 1, 2, 3, 4}).getIndexCount() == 5);
    CHECK(IndexBuffer(IndexBuffer::LINES, {0, 7}).requiredVertexCount() == 8);
    CHECK_THROWS_AS(IndexBuffer(IndexBuffer::LINES, {0, 1, 2}), Error);
    CHECK_THROWS_AS(IndexBuffer(IndexBuffer::TRIANGLES, {0, 1}), Error);
    CHECK_THROWS_AS(IndexBuffer(static_cast<IndexBuffer::PrimitiveType>(7), {0}), Error);
}

TEST_CASE("PointsLines: picking ignores points and lines", "[render][primitives][pick]") {
    Scene s = makeScene();
    // At the centroid (10.9, 24.75) of the front-facing triangle that the POINTS
    // indices {4, 5, 6} would make if read as a triangle list: nothing to hit.
    RayIntersection ri;
    CHECK_FALSE(s.world->pick(-1, 10.9f / float(N), 1.0f - 24.75f / float(N), *s.camera, &ri));
}
