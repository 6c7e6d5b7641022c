// tessera-embed: builds a scene in code — a camera, a light and a vertex-coloured,
// lit cube — renders it headlessly and writes a PNG. The whole embedding API in
// one page:  tessera-embed [OUT.png]
#include <engine/Graphics3D.h>
#include <engine/Light.h>
#include <engine/Mesh.h>
#include <engine/TriangleStripArray.h>
#include <loaders/ImageIO.h>

#include <array>
#include <cstdio>
#include <exception>
#include <memory>

using namespace tessera;

namespace {

// A unit cube: 6 faces × 4 vertices, each face its own normal and colour.
Ref<Mesh> makeCube() {
    struct Face { glm::vec3 n, u, v; glm::vec4 color; };
    const std::array<Face, 6> faces{{
        {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}, {0.9f, 0.3f, 0.2f, 1}},
        {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}, {0.2f, 0.8f, 0.3f, 1}},
        {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}, {0.3f, 0.4f, 0.9f, 1}},
        {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}, {0.9f, 0.9f, 0.2f, 1}},
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {0.8f, 0.3f, 0.8f, 1}},
        {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}, {0.2f, 0.8f, 0.9f, 1}},
    }};
    std::vector<float> pos, nrm, col;
    std::vector<std::uint32_t> idx;
    for (const Face& f : faces) {
        const auto base = static_cast<std::uint32_t>(pos.size() / 3);
        for (const auto& [a, b] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
            const glm::vec3 p = f.n + float(a) * f.u + float(b) * f.v;
            pos.insert(pos.end(), {p.x, p.y, p.z});
            nrm.insert(nrm.end(), {f.n.x, f.n.y, f.n.z});
            col.insert(col.end(), {f.color.r, f.color.g, f.color.b, f.color.a});
        }
        idx.insert(idx.end(), {base, base + 1, base + 2, base, base + 2, base + 3}); // counter-clockwise
    }
    const int n = static_cast<int>(pos.size() / 3);
    auto positions = std::make_shared<VertexArray>(n, 3, VertexArray::FLOAT);
    positions->set(0, n, std::span<const float>(pos));
    auto normals = std::make_shared<VertexArray>(n, 3, VertexArray::FLOAT);
    normals->set(0, n, std::span<const float>(nrm));
    auto colors = std::make_shared<VertexArray>(n, 4, VertexArray::FLOAT);
    colors->set(0, n, std::span<const float>(col));

    auto vb = std::make_shared<VertexBuffer>();
    vb->setPositions(positions, 0.5f); // M3G scale: the cube is 1 unit across
    vb->setNormals(normals);
    vb->setColors(colors);

    auto material = std::make_shared<Material>();
    material->setVertexColorTrackingEnable(true); // the colours feed ambient and diffuse
    material->setColor(Material::SPECULAR, {0.5f, 0.5f, 0.5f, 1});
    material->setShininess(32.0f);
    auto appearance = std::make_shared<Appearance>();
    appearance->setMaterial(material);
    return std::make_shared<Mesh>(vb, std::vector<Ref<IndexBuffer>>{std::make_shared<IndexBuffer>(idx)},
                                  std::vector<Ref<Appearance>>{appearance});
}

} // namespace

int main(int argc, char** argv) {
    const char* out = argc > 1 ? argv[1] : "embed.png";
    try {
        auto world = std::make_shared<World>();
        auto background = std::make_shared<Background>();
        background->setColor({0.1f, 0.1f, 0.15f, 1.0f});
        world->setBackground(background);

        auto cube = makeCube();
        cube->setOrientation(30.0f, {1, 1, 0});
        world->addChild(cube);

        auto camera = std::make_shared<Camera>();
        camera->setPerspective(45.0f, 0.0f, 0.1f, 100.0f); // aspect 0: the viewport's
        camera->setTranslation({0, 0, 3});
        world->addChild(camera);
        world->setActiveCamera(camera.get());

        auto sun = std::make_shared<Light>(); // DIRECTIONAL, shining along its −Z
        sun->setOrientation(-30.0f, {1, 0, 0});
        world->addChild(sun);
        auto ambient = std::make_shared<Light>();
        ambient->setMode(Light::AMBIENT);
        ambient->setColor({0.2f, 0.2f, 0.2f});
        world->addChild(ambient);

        Image2D image(Image2D::RGBA, 320, 240);
        Graphics3D g3d;
        g3d.bindTarget(image);
        g3d.render(*world);
        g3d.releaseTarget();
        loaders::writeImage(image, out);
        std::printf("tessera-embed: wrote %s\n", out);
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "tessera-embed: %s\n", e.what());
        return 1;
    }
}
