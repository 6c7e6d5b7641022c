// RenderedCubeTest: TextureCube::setRenderSource — cube maps the engine renders
// (GLTF-MAPPING.md root `cubeMaps` `render`). A viewpoint inside a box of six
// differently coloured walls: each face's centre texel must be the colour of the
// wall it looks at, and texels off the centre must follow GL's cube-face table
// (OES_texture_cube_map / GL 1.3 table 3.21: s = (sc/|ma| + 1)/2, t = (tc/|ma| + 1)/2
// with (sc, tc) per face), checked on a wall split into quadrants. The cube is
// re-rendered only after something changed (RenderStats::cubeFacesRendered).
#include "SceneBuilders.h"

#include <engine/Texture2D.h>
#include <engine/TextureCube.h>

#include <catch2/catch.hpp>

using namespace tessera;
using tessera::test::pixelAt;

namespace {

constexpr int FACE = 8;
using Rgb = std::array<int, 4>;

/// An unlit, two-sided quad p, p + u, p + u + v, p + v of colour `rgb`.
Ref<Mesh> quad(glm::vec3 p, glm::vec3 u, glm::vec3 v, glm::vec3 rgb) {
    const glm::vec3 c[4] = {p, p + u, p + u + v, p + v};
    std::vector<float> pos;
    for (const auto& q : c) pos.insert(pos.end(), {q.x, q.y, q.z});
    auto positions = std::make_shared<VertexArray>(4, 3, VertexArray::FLOAT);
    positions->set(0, 4, std::span<const float>(pos));
    auto vb = std::make_shared<VertexBuffer>();
    vb->setPositions(positions);
    vb->setDefaultColor({rgb, 1.0f});
    auto app = std::make_shared<Appearance>();
    auto pm = std::make_shared<PolygonMode>();
    pm->setCulling(PolygonMode::CULL_NONE);
    app->setPolygonMode(pm);
    return std::make_shared<Mesh>(vb, std::vector<Ref<IndexBuffer>>{std::make_shared<IndexBuffer>(
                                          std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3})},
                                  std::vector<Ref<Appearance>>{app});
}

Rgb rgb(glm::vec3 c) { return {int(c.r * 255), int(c.g * 255), int(c.b * 255), 255}; }

// Wall colours, in face order +X, −X, +Y, −Y, +Z, −Z; the +X wall is split into
// quadrants by the signs of (y, z), the +Y wall into halves by the sign of x.
const glm::vec3 WALL[6] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {1, 0, 1}, {0, 1, 1}};
const glm::vec3 PLUS_X[2][2] = {{{1, 0, 0}, {0.6f, 0, 0}}, {{1, 0.6f, 0.6f}, {0.6f, 0.2f, 0.2f}}}; // [y>0][z>0]
const glm::vec3 PLUS_Y_XNEG = {0.2f, 0.2f, 1}; // the +Y wall where x < 0 (x > 0: WALL[2])

struct Scene {
    Ref<World> world = std::make_shared<World>();
    Ref<Camera> camera = std::make_shared<Camera>();
    Ref<Group> viewpoint = std::make_shared<Group>();
    Ref<TextureCube> cube;
    Ref<Mesh> reflector, minusZWall;
};

Scene makeScene() {
    Scene s;
    const float d = 2.0f;
    // +X wall, four quadrants.
    for (int y = 0; y < 2; ++y)
        for (int z = 0; z < 2; ++z)
            s.world->addChild(quad({d, y ? 0.0f : -d, z ? 0.0f : -d}, {0, d, 0}, {0, 0, d}, PLUS_X[1 - y][1 - z]));
    s.world->addChild(quad({-d, -d, -d}, {0, 2 * d, 0}, {0, 0, 2 * d}, WALL[1]));
    s.world->addChild(quad({0, d, -d}, {d, 0, 0}, {0, 0, 2 * d}, WALL[2]));
    s.world->addChild(quad({-d, d, -d}, {d, 0, 0}, {0, 0, 2 * d}, PLUS_Y_XNEG));
    s.world->addChild(quad({-d, -d, -d}, {2 * d, 0, 0}, {0, 0, 2 * d}, WALL[3]));
    s.world->addChild(quad({-d, -d, d}, {2 * d, 0, 0}, {0, 2 * d, 0}, WALL[4]));
    s.minusZWall = quad({-d, -d, -d}, {2 * d, 0, 0}, {0, 2 * d, 0}, WALL[5]);
    s.world->addChild(s.minusZWall);
    s.world->addChild(s.viewpoint);

    std::array<Ref<Image2D>, 6> placeholder;
    for (auto& f : placeholder) f = std::make_shared<Image2D>(Image2D::RGB, 1, 1);
    s.cube = std::make_shared<TextureCube>(placeholder);
    s.cube->setRenderSource(s.viewpoint.get(), FACE, 0.1f, 10.0f);
    s.cube->setMinMagFilter(Texture::FILTER_NEAREST, Texture::FILTER_NEAREST);
    s.cube->setCoordinateGeneration(Texture::REFLECTION_MAP);
    s.cube->setBlending(Texture::FUNC_REPLACE);
    // The reflector, between the viewpoint and the +Z wall, seen by the camera:
    // it samples the cube, so it must not be drawn into it.
    s.reflector = quad({-0.5f, -0.5f, 1.0f}, {1, 0, 0}, {0, 1, 0}, {0.5f, 0.5f, 0.5f});
    s.reflector->getAppearance(0)->setTexture(0, s.cube);
    s.world->addChild(s.reflector);
    s.camera->setPerspective(60.0f, 1.0f, 0.1f, 10.0f);
    s.camera->setTranslation({0, 0, 1.8f});
    s.world->addChild(s.camera);
    s.world->setActiveCamera(s.camera.get());
    return s;
}

/// Texel (col, row) of face f: row 0 is t = 0.
Rgb texel(const TextureCube& cube, int f, int col, int row) {
    return pixelAt(*cube.getFace(static_cast<TextureCube::Face>(f)), col, row);
}

} // namespace

TEST_CASE("RenderedCube: each face's centre shows the wall it faces, oriented as GL's faces", "[render][texturing]") {
    Scene s = makeScene();
    CHECK(s.cube->getSize() == FACE);
    CHECK(s.cube->getRenderViewpoint() == s.viewpoint.get());
    Image2D img(Image2D::RGB, 32, 32);
    Graphics3D g3d(0);
    g3d.bindTarget(img);
    g3d.render(*s.world);
    CHECK(g3d.getStats().cubeFacesRendered == 6);

    // Centres: at the exact centre of a face the four middle texels of an even face
    // straddle the split of the +X and +Y walls, so those are checked by quadrant.
    for (int f = 1; f < 6; ++f) {
        if (f == 2) continue;
        INFO("face " << f);
        CHECK(texel(*s.cube, f, FACE / 2, FACE / 2) == rgb(WALL[f]));
        CHECK(texel(*s.cube, f, FACE / 2 - 1, FACE / 2 - 1) == rgb(WALL[f]));
    }
    // GL's table for +X: sc = −rz, tc = −ry. Texel (col, row) looks along
    // (1, −tc, −sc) with sc = 2(col + ½)/FACE − 1, tc = 2(row + ½)/FACE − 1.
    for (int row : {1, FACE - 2})
        for (int col : {1, FACE - 2}) {
            const float sc = 2.0f * (float(col) + 0.5f) / FACE - 1.0f, tc = 2.0f * (float(row) + 0.5f) / FACE - 1.0f;
            const float ry = -tc, rz = -sc;
            INFO("+X texel " << col << ", " << row);
            CHECK(texel(*s.cube, 0, col, row) == rgb(PLUS_X[ry > 0 ? 0 : 1][rz > 0 ? 0 : 1]));
        }
    // +Y: sc = +rx, tc = +rz: columns left of the middle look towards x < 0.
    CHECK(texel(*s.cube, 2, 1, FACE / 2) == rgb(PLUS_Y_XNEG));
    CHECK(texel(*s.cube, 2, FACE - 2, FACE / 2) == rgb(WALL[2]));

    // The main pass sees the reflector, showing the cube: at the image centre the
    // eye vector is (0, 0, −1) and the normal +z, so REFLECTION_MAP gives +z (eye
    // space = world space here): the +Z wall's colour.
    CHECK(pixelAt(img, 16, 16) == rgb(WALL[4]));
}

TEST_CASE("RenderedCube: re-rendered only after something it sees changed", "[render][texturing]") {
    Scene s = makeScene();
    Image2D img(Image2D::RGB, 32, 32);
    Graphics3D g3d(0);
    g3d.bindTarget(img);
    auto faces = [&] {
        g3d.render(*s.world);
        return g3d.getStats().cubeFacesRendered;
    };
    CHECK(faces() == 6);
    CHECK(faces() == 0);
    s.camera->setTranslation({0.1f, 0, 1.7f}); // the rendering camera alone
    CHECK(faces() == 0);
    s.minusZWall->getVertexBuffer()->setDefaultColor({1, 1, 1, 1});
    CHECK(faces() == 6);
    CHECK(texel(*s.cube, 5, FACE / 2, FACE / 2) == Rgb{255, 255, 255, 255});
    CHECK(faces() == 0);
    s.viewpoint->setTranslation({0.5f, 0, 0});
    CHECK(faces() == 6);
    // A cube no drawn appearance samples is not rendered.
    s.reflector->setRenderingEnable(false);
    s.viewpoint->setTranslation({0, 0, 0});
    CHECK(faces() == 0);
}

TEST_CASE("RenderedCube: argument checks, references and duplicate()", "[engine][texturing]") {
    Scene s = makeScene();
    CHECK_THROWS_WITH(s.cube->setRenderSource(nullptr, 8, 0.1f, 10.0f),
                      Catch::Contains("TextureCube::setRenderSource()"));
    CHECK_THROWS_WITH(s.cube->setRenderSource(s.viewpoint.get(), 0, 0.1f, 10.0f),
                      "TextureCube::setRenderSource(): size 0 is not in [1, 8192]");
    CHECK_THROWS_AS(s.cube->setRenderSource(s.viewpoint.get(), 8, 1.0f, 1.0f), Error);
    const auto refs = s.cube->getReferences();
    CHECK(std::find(refs.begin(), refs.end(), s.viewpoint.get()) != refs.end());
    const Ref<TextureCube> copy = duplicate(*s.cube);
    CHECK(copy->getRenderViewpoint() == s.viewpoint.get());
    CHECK(copy->getFace(TextureCube::POSITIVE_X) != s.cube->getFace(TextureCube::POSITIVE_X)); // its own faces
    CHECK(copy->getSize() == FACE);
}
