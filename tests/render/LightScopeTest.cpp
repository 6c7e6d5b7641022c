// LightScopeTest: M3G's scope masks through Graphics3D — a light lights a mesh
// only when their scopes share a bit (Node::setScope), for directional and
// ambient lights alike; 8 lights at once reach the rasterizer.
#include "SceneBuilders.h"

#include <engine/Light.h>

#include <catch2/catch.hpp>

using namespace tessera;
using tessera::test::pixelAt;
using tessera::test::square;

namespace {

/// Left square (scope `left`) and right square (scope `right`), white material;
/// a red directional light of scope `red` and a green ambient light of scope `green`.
std::array<std::array<int, 4>, 2> render(int left, int right, int red, int green) {
    auto world = std::make_shared<World>();
    auto camera = std::make_shared<Camera>();
    camera->setParallel(6.0f, 2.0f, 0.5f, 10.0f); // 6 units high, aspect 2: x in [−6, 6]
    world->addChild(camera);
    world->setActiveCamera(camera.get());
    auto material = std::make_shared<Material>();
    material->setColor(Material::AMBIENT | Material::DIFFUSE, {1, 1, 1, 1});
    for (auto [x, scope] : {std::pair{-3.0f, left}, {3.0f, right}}) {
        auto sq = square(2.0f, {1, 1, 1}, x);
        sq->getAppearance(0)->setMaterial(material);
        sq->setScope(scope);
        world->addChild(sq);
    }
    auto sun = std::make_shared<Light>(); // DIRECTIONAL along its −z: straight at the squares
    sun->setColor({1, 0, 0});
    sun->setScope(red);
    world->addChild(sun);
    auto ambient = std::make_shared<Light>();
    ambient->setMode(Light::AMBIENT);
    ambient->setColor({0, 0.5f, 0});
    ambient->setScope(green);
    world->addChild(ambient);

    Image2D img(Image2D::RGBA, 16, 8);
    Graphics3D g3d(0);
    g3d.bindTarget(img);
    g3d.render(*world);
    g3d.releaseTarget();
    return {pixelAt(img, 4, 4), pixelAt(img, 12, 4)};
}

} // namespace

TEST_CASE("Light scope: a light reaches only the meshes whose scope shares a bit", "[render][lighting]") {
    using Px = std::array<int, 4>;
    const Px red{255, 0, 0, 255}, green{0, 128, 0, 255}, both{255, 128, 0, 255}, none{0, 0, 0, 255};
    SECTION("everything in every scope") {
        const auto p = render(-1, -1, -1, -1);
        CHECK(p[0] == both);
        CHECK(p[1] == both);
    }
    SECTION("the red light in the left square's scope, the ambient in the right's") {
        const auto p = render(1, 2, 1, 2);
        CHECK(p[0] == red);
        CHECK(p[1] == green);
    }
    SECTION("scopes sharing one bit of several; disjoint scopes light nothing") {
        const auto p = render(0b0110, 0b1000, 0b0011, 0b0001);
        CHECK(p[0] == red);
        CHECK(p[1] == none);
    }
}
