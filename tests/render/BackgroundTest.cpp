// BackgroundTest: M3G's Background through Graphics3D — colour, the image with
// its crop rectangle and BORDER/REPEAT per axis, the colour and depth clear
// enables, and the scene's default fog — against hand-computed images.
//
// The image used throughout is 2×2 RGBA, texels (row 0 first)
//     A = (10, 20, 30, 40)   B = (50, 60, 70, 80)
//     C = (90, 100, 110, 120) D = (130, 140, 150, 160)
// shown in a 4×4 target. Pixel x of the viewport samples image column
// floor(cropX + (x + ½)·cropW / 4) (NEAREST at the centre), likewise rows.
#include "SceneBuilders.h"

#include <catch2/catch.hpp>

#include <array>
#include <memory>
#include <vector>

using namespace tessera;

namespace {

using Px = std::array<int, 4>;
constexpr Px A{10, 20, 30, 40}, B{50, 60, 70, 80}, C{90, 100, 110, 120}, D{130, 140, 150, 160};
constexpr Px BG{255, 0, 0, 255}; // the background colour (1, 0, 0, 1)

Ref<Image2D> image2x2() {
    std::vector<std::uint8_t> px;
    for (const Px& p : {A, B, C, D})
        for (int c : p) px.push_back(static_cast<std::uint8_t>(c));
    return std::make_shared<Image2D>(Image2D::RGBA, 2, 2, px);
}

struct Scene {
    Ref<World> world = std::make_shared<World>();
    Ref<Camera> camera = std::make_shared<Camera>();
    Ref<Background> background = std::make_shared<Background>();

    Scene() {
        camera->setPerspective(60.0f, 1.0f, 0.5f, 10.0f);
        world->addChild(camera);
        world->setActiveCamera(camera.get());
        background->setColor({1, 0, 0, 1});
        world->setBackground(background);
    }
};

/// Renders into `image` (bound for this call only).
void render(World& world, Image2D& image, Graphics3D& g3d) {
    g3d.bindTarget(image);
    g3d.render(world);
    g3d.releaseTarget();
}

Px at(const Image2D& img, int x, int y) { return tessera::test::pixelAt(img, x, y); }

void requireImage(const Image2D& img, const std::array<std::array<Px, 4>, 4>& expected) {
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) {
            INFO("pixel " << x << "," << y);
            REQUIRE(at(img, x, y) == expected[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)]);
        }
}

using tessera::test::square;

} // namespace

TEST_CASE("Background: colour fills the viewport", "[render][background]") {
    Scene s;
    Image2D img(Image2D::RGBA, 4, 4);
    Graphics3D g3d(0);
    render(*s.world, img, g3d);
    requireImage(img, {{{BG, BG, BG, BG}, {BG, BG, BG, BG}, {BG, BG, BG, BG}, {BG, BG, BG, BG}}});
}

TEST_CASE("Background: the whole image scaled to the viewport, NEAREST", "[render][background]") {
    Scene s;
    s.background->setImage(image2x2());
    CHECK(s.background->getCropWidth() == 2); // setImage resets the crop to the image
    Image2D img(Image2D::RGBA, 4, 4);
    Graphics3D g3d(0);
    render(*s.world, img, g3d);
    requireImage(img, {{{A, A, B, B}, {A, A, B, B}, {C, C, D, D}, {C, C, D, D}}});
}

TEST_CASE("Background: crop beyond the image, BORDER and REPEAT per axis", "[render][background]") {
    Image2D img(Image2D::RGBA, 4, 4);
    Graphics3D g3d(0);
    SECTION("x: crop (−1, 0, 4, 2) — columns −1, 0, 1, 2; rows 0, 0, 1, 1") {
        Scene s;
        s.background->setImage(image2x2());
        s.background->setCrop(-1, 0, 4, 2);
        s.background->setImageMode(Background::BORDER, Background::BORDER);
        render(*s.world, img, g3d);
        requireImage(img, {{{BG, A, B, BG}, {BG, A, B, BG}, {BG, C, D, BG}, {BG, C, D, BG}}});
        s.background->setImageMode(Background::REPEAT, Background::BORDER); // −1 → 1, 2 → 0
        render(*s.world, img, g3d);
        requireImage(img, {{{B, A, B, A}, {B, A, B, A}, {D, C, D, C}, {D, C, D, C}}});
    }
    SECTION("y: crop (0, 1, 2, 4) — rows 1, 2, 3, 4") {
        Scene s;
        s.background->setImage(image2x2());
        s.background->setCrop(0, 1, 2, 4);
        s.background->setImageMode(Background::REPEAT, Background::BORDER);
        render(*s.world, img, g3d);
        requireImage(img, {{{C, C, D, D}, {BG, BG, BG, BG}, {BG, BG, BG, BG}, {BG, BG, BG, BG}}});
        s.background->setImageMode(Background::BORDER, Background::REPEAT); // rows 1, 0, 1, 0
        render(*s.world, img, g3d);
        requireImage(img, {{{C, C, D, D}, {A, A, B, B}, {C, C, D, D}, {A, A, B, B}}});
    }
    SECTION("a crop of one texel magnifies it; an RGB image has alpha 1") {
        Scene s;
        s.background->setImage(std::make_shared<Image2D>(Image2D::RGB, 2, 1, std::vector<std::uint8_t>{1, 2, 3, 4, 5, 6}));
        s.background->setCrop(1, 0, 1, 1);
        render(*s.world, img, g3d);
        const Px t{4, 5, 6, 255};
        requireImage(img, {{{t, t, t, t}, {t, t, t, t}, {t, t, t, t}, {t, t, t, t}}});
    }
}

TEST_CASE("Background: colour clear off keeps the target and skips the image", "[render][background]") {
    Scene s;
    s.background->setImage(image2x2());
    s.background->setColorClearEnable(false);
    Image2D img(Image2D::RGBA, 4, 4, std::vector<std::uint8_t>(64, 7));
    Graphics3D g3d(0);
    render(*s.world, img, g3d);
    const Px k{7, 7, 7, 7};
    requireImage(img, {{{k, k, k, k}, {k, k, k, k}, {k, k, k, k}, {k, k, k, k}}});
}

TEST_CASE("Background: depth clear off keeps the previous frame's depth", "[render][background]") {
    // Frame 1 draws a near green square (writing depth); frame 2 clears colour only
    // and draws a far blue square, which the kept depth hides.
    Image2D img(Image2D::RGBA, 4, 4);
    Graphics3D g3d(0);
    g3d.bindTarget(img);
    Scene near;
    near.world->addChild(square(1.0f, {0, 1, 0}));
    g3d.render(*near.world);
    CHECK(at(img, 1, 1) == Px{0, 255, 0, 255});

    Scene far;
    far.world->addChild(square(2.0f, {0, 0, 1}));
    far.background->setDepthClearEnable(false);
    g3d.render(*far.world);
    CHECK(at(img, 1, 1) == BG); // hidden by frame 1's depth
    far.background->setDepthClearEnable(true);
    g3d.render(*far.world);
    CHECK(at(img, 1, 1) == Px{0, 0, 255, 255});
    g3d.releaseTarget();
}

TEST_CASE("Background: bad images, modes and crops are refused", "[render][background]") {
    Background bg;
    CHECK_THROWS_AS(bg.setImage(std::make_shared<Image2D>(Image2D::LUMINANCE, 2, 2)), Error);
    CHECK_THROWS_AS(bg.setImageMode(static_cast<Background::ImageMode>(7), Background::BORDER), Error);
    CHECK_THROWS_AS(bg.setCrop(0, 0, -1, 4), Error);
}

TEST_CASE("Fog: the World's fog applies to appearances without one, unless they opt out", "[render][fog]") {
    // A white square at eye depth 2 with LINEAR fog from 1 to 3: f = 0.5, so the
    // colour is 0.5·1 + 0.5·fog = (0.5, 0.5, 1) for a blue fog.
    auto run = [](bool sceneFog, bool optOut) {
        Scene s;
        auto sq = square(2.0f, {1, 1, 1});
        if (optOut) sq->getAppearance(0)->setSceneFogEnable(false);
        s.world->addChild(sq);
        if (sceneFog) {
            auto fog = std::make_shared<Fog>();
            fog->setMode(Fog::LINEAR);
            fog->setLinear(1.0f, 3.0f);
            fog->setColor({0, 0, 1});
            s.world->setFog(fog);
        }
        Image2D img(Image2D::RGBA, 4, 4);
        Graphics3D g3d(0);
        render(*s.world, img, g3d);
        return at(img, 1, 1);
    };
    CHECK(run(false, false) == Px{255, 255, 255, 255});
    CHECK(run(true, false) == Px{128, 128, 255, 255});
    CHECK(run(true, true) == Px{255, 255, 255, 255});
}
