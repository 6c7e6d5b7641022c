// Camera projections against the glFrustum / glOrtho formulas (GLES 1.1 §2.10.2).
#include <engine/Camera.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace tessera;

TEST_CASE("Camera: perspective matches glFrustum", "[engine][camera]") {
    Camera c;
    c.setPerspective(60.0f, 2.0f, 1.0f, 10.0f);
    const glm::mat4 p = c.getProjection(1.0f); // the camera's own aspect wins
    const double f = 1.0 / std::tan(30.0 * 3.14159265358979323846 / 180.0);
    REQUIRE(p[0][0] == Approx(f / 2.0));
    REQUIRE(p[1][1] == Approx(f));
    REQUIRE(p[2][2] == Approx((10.0 + 1.0) / (1.0 - 10.0)));
    REQUIRE(p[3][2] == Approx(2.0 * 10.0 * 1.0 / (1.0 - 10.0)));
    REQUIRE(p[2][3] == -1.0f);
    // The near plane maps to NDC z = −1 and the far plane to +1.
    glm::vec4 n = p * glm::vec4(0, 0, -1, 1), fa = p * glm::vec4(0, 0, -10, 1);
    REQUIRE(n.z / n.w == Approx(-1.0f));
    REQUIRE(fa.z / fa.w == Approx(1.0f));
}

TEST_CASE("Camera: aspect 0 uses the viewport's", "[engine][camera]") {
    Camera c;
    c.setPerspective(90.0f, 0.0f, 0.5f, 5.0f);
    REQUIRE(c.getProjection(4.0f)[0][0] == Approx(0.25f));
    REQUIRE(c.getProjection(1.0f)[0][0] == Approx(1.0f));
}

TEST_CASE("Camera: infinite far plane is the limit", "[engine][camera]") {
    Camera c;
    c.setPerspective(90.0f, 1.0f, 0.5f, std::numeric_limits<float>::infinity());
    const glm::mat4 p = c.getProjection(1.0f);
    REQUIRE(p[2][2] == -1.0f);
    REQUIRE(p[3][2] == -1.0f);
    const glm::vec4 n = p * glm::vec4(0, 0, -0.5f, 1);
    REQUIRE(n.z / n.w == Approx(-1.0f));
}

TEST_CASE("Camera: parallel matches glOrtho", "[engine][camera]") {
    Camera c;
    c.setParallel(4.0f, 1.5f, 1.0f, 3.0f); // height 4, width 6
    const glm::mat4 p = c.getProjection(1.0f);
    REQUIRE(p[0][0] == Approx(2.0f / 6.0f));
    REQUIRE(p[1][1] == Approx(0.5f));
    REQUIRE(p[2][2] == Approx(-1.0f));
    REQUIRE(p[3][2] == Approx(-2.0f));
    REQUIRE(p[3][3] == 1.0f);
}

TEST_CASE("Camera: bad parameters are refused with the value", "[engine][camera]") {
    Camera c;
    REQUIRE_THROWS_WITH(c.setPerspective(45.0f, 1.0f, 1.0f, 1.0f),
                        "Camera::setPerspective(): far 1 must be greater than near 1");
    REQUIRE_THROWS_WITH(c.setPerspective(180.0f, 1.0f, 1.0f, 2.0f),
                        "Camera::setPerspective(): fovy 180 not in (0, 180)");
    REQUIRE_THROWS_WITH(c.setParallel(1.0f, 1.0f, 2.0f, 2.0f),
                        "Camera::setParallel(): near 2 and far 2 must differ and be finite");
}
