// AlphaFuncMaskTest: CompositingMode's Tessera additions in pixels — the alpha
// test with each of GL's 8 compare functions (glAlphaFunc) and the 16 per-channel
// colour write masks (glColorMask) — and their M3G meanings (setAlphaThreshold is
// GEQUAL, or ALWAYS for 0; setColorWriteEnable is R, G and B together).
//
// The alpha-test expectation is the GLES 1.1 formula (§4.1.4) written out here,
// applied to each pixel's 8-bit fragment alpha. That alpha is read back from the
// same ramp drawn with no test and alpha written (REPLACE stores the fragment's
// colour converted to 8 bits, the conversion the test compares in), and checked
// against the ramp's own formula to within one step.
#include <engine/Background.h>
#include <engine/Graphics3D.h>
#include <engine/Mesh.h>

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

using namespace tessera;

namespace {

constexpr int RAMP_W = 256, RAMP_H = 4;

/// GL's conversion of a [0, 1] value to an 8-bit unsigned normalized one (round to nearest).
int unorm8(float v) { return static_cast<int>(std::floor(v * 255.0f + 0.5f)); }

/// GLES 1.1 §4.1.4: the fragment passes when its alpha `func` the reference.
bool alphaPasses(CompositingMode::CompareFunc func, int alpha, int ref) {
    switch (func) {
    case CompositingMode::NEVER: return false;
    case CompositingMode::LESS: return alpha < ref;
    case CompositingMode::EQUAL: return alpha == ref;
    case CompositingMode::LEQUAL: return alpha <= ref;
    case CompositingMode::GREATER: return alpha > ref;
    case CompositingMode::NOTEQUAL: return alpha != ref;
    case CompositingMode::GEQUAL: return alpha >= ref;
    case CompositingMode::ALWAYS: return true;
    }
    return false;
}

/// A World with a parallel camera one unit per pixel over a w×h target and a
/// Background of colour `clear`.
Ref<World> pixelWorld(int w, int h, glm::vec4 clear) {
    auto world = std::make_shared<World>();
    auto camera = std::make_shared<Camera>();
    camera->setParallel(static_cast<float>(h), static_cast<float>(w) / static_cast<float>(h), 0.5f, 50.0f);
    camera->setTranslation({0, 0, 10});
    world->addChild(camera);
    world->setActiveCamera(camera.get());
    auto bg = std::make_shared<Background>();
    bg->setColor(clear);
    world->setBackground(bg);
    return world;
}

/// A w×h rectangle covering the whole w×h view, no Material (the vertex colour is
/// the fragment colour). `colors` are the RGBA of the corners (−x−y, +x−y, +x+y, −x+y).
Ref<Mesh> fullRect(int w, int h, const std::vector<float>& colors, const Ref<CompositingMode>& cm) {
    const float x = static_cast<float>(w) / 2, y = static_cast<float>(h) / 2;
    const std::vector<float> pos = {-x, -y, 0, x, -y, 0, x, y, 0, -x, y, 0};
    auto positions = std::make_shared<VertexArray>(4, 3, VertexArray::FLOAT);
    positions->set(0, 4, std::span<const float>(pos));
    auto col = std::make_shared<VertexArray>(4, 4, VertexArray::FLOAT);
    col->set(0, 4, std::span<const float>(colors));
    auto vb = std::make_shared<VertexBuffer>();
    vb->setPositions(positions, 1.0f);
    vb->setColors(col);
    auto app = std::make_shared<Appearance>();
    app->setCompositingMode(cm);
    return std::make_shared<Mesh>(vb, std::vector<Ref<IndexBuffer>>{std::make_shared<IndexBuffer>(
                                          std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3})},
                                  std::vector<Ref<Appearance>>{app});
}

std::array<int, 4> pixel(const Image2D& img, int x, int y) {
    const std::uint8_t* p = img.pixels().data() + (static_cast<std::size_t>(y) * img.getWidth() + x) * 4;
    return {p[0], p[1], p[2], p[3]};
}

} // namespace

TEST_CASE("AlphaFunc: each alpha-test function passes exactly the pixels its formula selects", "[render][alpha]") {
    // White, alpha 0 on the left edge to 1 on the right; cleared to black, alpha 0.
    auto cm = std::make_shared<CompositingMode>();
    auto world = pixelWorld(RAMP_W, RAMP_H, {0, 0, 0, 0});
    world->addChild(fullRect(RAMP_W, RAMP_H, {1, 1, 1, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0}, cm));

    // One Graphics3D and one CompositingMode for every draw: changing the function
    // must reach the fragment program (a key without it would reuse the last one).
    Graphics3D g3d(0);
    Image2D img(Image2D::RGBA, RAMP_W, RAMP_H);
    g3d.bindTarget(img);

    // The fragment alphas, with no test.
    g3d.render(*world);
    std::vector<int> alpha(RAMP_W * RAMP_H);
    for (int y = 0; y < RAMP_H; ++y)
        for (int x = 0; x < RAMP_W; ++x) {
            const auto p = pixel(img, x, y);
            REQUIRE(p[0] == 255); // covered
            const int a = p[3];
            // The ramp at the pixel centre: α = (x + ½) / w.
            const int expected = unorm8((static_cast<float>(x) + 0.5f) / RAMP_W);
            REQUIRE(std::abs(a - expected) <= 1);
            alpha[static_cast<std::size_t>(y * RAMP_W + x)] = a;
        }

    const CompositingMode::CompareFunc funcs[] = {CompositingMode::NEVER,   CompositingMode::LESS,
                                                  CompositingMode::EQUAL,   CompositingMode::LEQUAL,
                                                  CompositingMode::GREATER, CompositingMode::NOTEQUAL,
                                                  CompositingMode::GEQUAL,  CompositingMode::ALWAYS};
    for (float ref : {0.0f, 0.25f, 0.5f, 1.0f})
        for (auto func : funcs) {
            CAPTURE(int(func) - CompositingMode::NEVER, ref);
            cm->setAlphaTest(func, ref);
            REQUIRE(cm->getAlphaFunc() == func);
            g3d.render(*world);
            const int r = unorm8(ref);
            int passed = 0, expectedPassed = 0;
            for (int y = 0; y < RAMP_H; ++y)
                for (int x = 0; x < RAMP_W; ++x) {
                    const int a = alpha[static_cast<std::size_t>(y * RAMP_W + x)];
                    const bool expected = alphaPasses(func, a, r);
                    const bool drawn = pixel(img, x, y)[0] == 255;
                    if (drawn != expected) {
                        CAPTURE(x, y, a, r);
                        REQUIRE(drawn == expected);
                    }
                    passed += drawn;
                    expectedPassed += expected;
                }
            REQUIRE(passed == expectedPassed);
        }
    // The ramp's step is under one level, so EQUAL at 128 passes a few pixels, not none.
    cm->setAlphaTest(CompositingMode::EQUAL, 0.5f);
    g3d.render(*world);
    int equal = 0;
    for (int x = 0; x < RAMP_W; ++x) equal += pixel(img, x, 0)[0] == 255;
    CHECK(equal >= 1);
    g3d.releaseTarget();
}

TEST_CASE("AlphaFunc: M3G's alpha threshold is a GEQUAL test, 0 none", "[render][alpha]") {
    auto cm = std::make_shared<CompositingMode>();
    auto world = pixelWorld(RAMP_W, RAMP_H, {0, 0, 0, 0});
    world->addChild(fullRect(RAMP_W, RAMP_H, {1, 1, 1, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0}, cm));
    Graphics3D g3d(0);
    Image2D threshold(Image2D::RGBA, RAMP_W, RAMP_H), gequal(Image2D::RGBA, RAMP_W, RAMP_H);
    cm->setAlphaThreshold(0.4f);
    g3d.bindTarget(threshold);
    g3d.render(*world);
    g3d.releaseTarget();
    cm->setAlphaTest(CompositingMode::GEQUAL, 0.4f);
    g3d.bindTarget(gequal);
    g3d.render(*world);
    g3d.releaseTarget();
    REQUIRE(std::vector<std::uint8_t>(threshold.pixels().begin(), threshold.pixels().end()) ==
            std::vector<std::uint8_t>(gequal.pixels().begin(), gequal.pixels().end()));
    // Left of the threshold nothing is drawn, right of it everything.
    CHECK(pixel(threshold, 10, 1)[0] == 0);
    CHECK(pixel(threshold, 240, 1)[0] == 255);
}

TEST_CASE("ColorMask: each of the 16 colour write masks keeps the masked channels of the clear colour",
          "[render][mask]") {
    constexpr int W = 8, H = 8;
    const std::array<int, 4> clear8 = {40, 80, 120, 200}, quad8 = {230, 20, 170, 60};
    auto f = [](int v) { return static_cast<float>(v) / 255.0f; };
    const glm::vec4 clear{f(clear8[0]), f(clear8[1]), f(clear8[2]), f(clear8[3])};
    std::vector<float> colors;
    for (int v = 0; v < 4; ++v)
        for (int c : quad8) colors.push_back(f(c));
    auto cm = std::make_shared<CompositingMode>();
    auto world = pixelWorld(W, H, clear);
    world->addChild(fullRect(W, H, colors, cm));
    Graphics3D g3d(0);
    Image2D img(Image2D::RGBA, W, H);
    g3d.bindTarget(img);
    for (int bits = 0; bits < 16; ++bits) {
        const std::array<bool, 4> mask = {(bits & 1) != 0, (bits & 2) != 0, (bits & 4) != 0, (bits & 8) != 0};
        CAPTURE(mask[0], mask[1], mask[2], mask[3]);
        cm->setColorWriteMask(mask[0], mask[1], mask[2], mask[3]);
        REQUIRE(cm->getColorWriteMask() == mask);
        g3d.render(*world); // the Background clears, the rectangle writes the unmasked channels
        std::array<int, 4> expected{};
        for (std::size_t c = 0; c < 4; ++c) expected[c] = mask[c] ? quad8[c] : clear8[c];
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x) {
                CAPTURE(x, y);
                REQUIRE(pixel(img, x, y) == expected);
            }
    }
    g3d.releaseTarget();
}

TEST_CASE("CompositingMode: the alpha test and colour mask keep M3G's meanings", "[engine][compositing]") {
    CompositingMode cm;
    CHECK(cm.getAlphaFunc() == CompositingMode::ALWAYS);
    CHECK(cm.getAlphaThreshold() == 0.0f);
    CHECK(cm.getColorWriteMask() == std::array<bool, 4>{true, true, true, true});

    cm.setAlphaThreshold(0.3f);
    CHECK(cm.getAlphaFunc() == CompositingMode::GEQUAL);
    CHECK(cm.getAlphaThreshold() == 0.3f);
    cm.setAlphaThreshold(0.0f);
    CHECK(cm.getAlphaFunc() == CompositingMode::ALWAYS);
    cm.setAlphaTest(CompositingMode::LESS, 0.75f);
    CHECK(cm.getAlphaFunc() == CompositingMode::LESS);
    CHECK(cm.getAlphaThreshold() == 0.75f);
    CHECK_THROWS_AS(cm.setAlphaTest(CompositingMode::LESS, 1.5f), Error);
    CHECK_THROWS_AS(cm.setAlphaTest(CompositingMode::LESS, -0.1f), Error);
    CHECK_THROWS_AS(cm.setAlphaTest(static_cast<CompositingMode::CompareFunc>(511), 0.5f), Error);
    CHECK_THROWS_AS(cm.setAlphaTest(static_cast<CompositingMode::CompareFunc>(520), 0.5f), Error);
    CHECK(cm.getAlphaFunc() == CompositingMode::LESS); // a refused call changes nothing

    cm.setColorWriteMask(true, false, true, false);
    CHECK_FALSE(cm.isColorWriteEnabled());
    CHECK_FALSE(cm.isAlphaWriteEnabled());
    cm.setAlphaWriteEnable(true); // alpha only
    CHECK(cm.getColorWriteMask() == std::array<bool, 4>{true, false, true, true});
    cm.setColorWriteEnable(true); // R, G and B, alpha left alone
    CHECK(cm.getColorWriteMask() == std::array<bool, 4>{true, true, true, true});
    CHECK(cm.isColorWriteEnabled());
    cm.setColorWriteEnable(false);
    CHECK(cm.getColorWriteMask() == std::array<bool, 4>{false, false, false, true});

    cm.setColorWriteMask(false, true, false, true);
    cm.setAlphaTest(CompositingMode::NOTEQUAL, 0.25f);
    auto copy = std::static_pointer_cast<CompositingMode>(cm.duplicate());
    CHECK(copy->getAlphaFunc() == CompositingMode::NOTEQUAL);
    CHECK(copy->getAlphaThreshold() == 0.25f);
    CHECK(copy->getColorWriteMask() == std::array<bool, 4>{false, true, false, true});
}
