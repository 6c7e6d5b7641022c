// Transformable and Node transforms against hand-computed matrices.
#include <engine/Group.h>
#include <engine/Transformable.h>

#include <catch2/catch.hpp>

#include <glm/gtc/matrix_transform.hpp>

using namespace tessera;

namespace {
void requireNear(const glm::mat4& a, const glm::mat4& b, float eps = 1e-5f) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) {
            INFO("element [" << c << "][" << r << "]");
            REQUIRE(a[c][r] == Approx(b[c][r]).margin(eps));
        }
}
struct Plain : Transformable {};
} // namespace

TEST_CASE("Transformable: composite is T·R·S·M", "[engine][transform]") {
    Plain t;
    t.setTranslation({1, 2, 3});
    t.setOrientation(90.0f, {0, 0, 1});
    t.setScale({2, 3, 4});
    glm::mat4 m(1.0f);
    m[3][0] = 5; // generic: translate x by 5
    t.setTransform(m);

    // Hand-computed: S·M maps (x,y,z) → (2(x+5), 3y, 4z); R (90° about z) maps
    // (a,b,c) → (−b, a, c); T adds (1,2,3). So the point (1,1,1) goes to
    // S·M: (12, 3, 4) → R: (−3, 12, 4) → T: (−2, 14, 7).
    const glm::vec4 p = t.getCompositeTransform() * glm::vec4(1, 1, 1, 1);
    REQUIRE(p.x == Approx(-2.0f));
    REQUIRE(p.y == Approx(14.0f));
    REQUIRE(p.z == Approx(7.0f));
    REQUIRE(p.w == Approx(1.0f));
}

TEST_CASE("Transformable: quaternion and angle-axis agree", "[engine][transform]") {
    Plain a, b;
    a.setOrientation(30.0f, {1, 1, 0});
    // glTF order (x, y, z, w) for 30° about normalize(1,1,0): sin 15° / √2, cos 15°.
    const float s = std::sin(glm::radians(15.0f)) / std::sqrt(2.0f), c = std::cos(glm::radians(15.0f));
    b.setOrientation(glm::quat(c, s, s, 0));
    requireNear(a.getCompositeTransform(), b.getCompositeTransform());
}

TEST_CASE("Node: world transform and getTransformTo", "[engine][transform]") {
    auto root = std::make_shared<Group>();
    auto a = std::make_shared<Group>();
    auto b = std::make_shared<Group>();
    root->addChild(a);
    root->addChild(b);
    a->setTranslation({1, 0, 0});
    b->setTranslation({0, 2, 0});
    b->setScale({2, 2, 2});

    glm::mat4 aToB;
    REQUIRE(a->getTransformTo(*b, aToB));
    // A point at a's origin is at world (1,0,0); in b's space (world − (0,2,0)) / 2.
    const glm::vec4 p = aToB * glm::vec4(0, 0, 0, 1);
    REQUIRE(p.x == Approx(0.5f));
    REQUIRE(p.y == Approx(-1.0f));
    REQUIRE(p.z == Approx(0.0f));

    Group other;
    glm::mat4 unused;
    REQUIRE_FALSE(a->getTransformTo(other, unused));
}

TEST_CASE("Node: getTransformTo a singular node is an arithmetic error", "[engine][transform]") {
    auto root = std::make_shared<Group>();
    auto flat = std::make_shared<Group>();
    root->addChild(flat);
    flat->setScale({1, 0, 1});
    glm::mat4 m;
    try {
        root->getTransformTo(*flat, m);
        FAIL("expected an error");
    } catch (const Error& e) {
        REQUIRE(e.code() == ErrorCode::Arithmetic);
        REQUIRE(std::string(e.what()) == "Node::getTransformTo(): the target's transform is singular");
    }
}
