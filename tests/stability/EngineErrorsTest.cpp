// EngineErrorsTest: the degenerate cameras the engine refuses, with the exact
// messages of engine/src/scene/Camera.cpp and engine/src/render/Graphics3D.cpp.
#include <engine/Graphics3D.h>
#include <engine/Mesh.h>

#include <catch2/catch.hpp>

using namespace tessera;

TEST_CASE("Engine: near == far is refused with the value", "[stability][engine]") {
    Camera c;
    REQUIRE_THROWS_WITH(c.setPerspective(45.0f, 1.0f, 1.0f, 1.0f),
                        "Camera::setPerspective(): far 1 must be greater than near 1");
    REQUIRE_THROWS_WITH(c.setParallel(2.0f, 1.0f, 3.0f, 3.0f),
                        "Camera::setParallel(): near 3 and far 3 must differ and be finite");
    try {
        c.setPerspective(45.0f, 1.0f, 0.5f, 0.5f);
        FAIL("no error");
    } catch (const Error& e) {
        CHECK(e.code() == ErrorCode::IllegalArgument);
    }
}

TEST_CASE("Engine: a singular camera transform is an ArithmeticError", "[stability][engine]") {
    auto world = std::make_shared<World>();
    auto camera = std::make_shared<Camera>();
    camera->setPerspective(60.0f, 1.0f, 0.1f, 10.0f);
    world->addChild(camera);
    world->setActiveCamera(camera.get());
    Image2D image(Image2D::RGBA, 16, 16);
    Graphics3D g3d(0);
    g3d.bindTarget(image);
    for (const glm::vec3 s : {glm::vec3(0, 1, 1), glm::vec3(1, 1, 0), glm::vec3(0, 0, 0)}) {
        camera->setScale(s);
        try {
            g3d.render(*world);
            FAIL("no error");
        } catch (const Error& e) {
            CHECK(e.code() == ErrorCode::Arithmetic);
            CHECK(std::string(e.what()) == "Graphics3D::render(): the camera's transform is singular");
        }
    }
    // The failed frames leave Graphics3D usable.
    camera->setScale({1, 1, 1});
    CHECK_NOTHROW(g3d.render(*world));
    g3d.releaseTarget();
}
