// GltfImporter: the default mapping of GLTF-MAPPING.md §1 on Khronos samples
// (skipped when the corpus is absent) and on small files of tests/loaders/data.
#include "LoaderTestUtil.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <limits>

using namespace loaders_test;
using tessera::Light;
using tessera::loaders::importGltf;
using tessera::loaders::ImportOptions;

namespace {

int totalVertices(const Collected& c) {
    int n = 0;
    for (auto* m : c.meshes) n += m->getVertexBuffer()->getVertexCount();
    return n;
}

} // namespace

TEST_CASE("GltfImporter: Box in every variant", "[loaders][gltf]") {
    for (const char* variant : {"Box/glTF/Box.gltf", "Box/glTF-Embedded/Box.gltf", "Box/glTF-Binary/Box.glb"}) {
        const auto file = sample(variant);
        if (file.empty()) return;
        INFO(variant);
        auto r = importGltf(file);
        auto c = collect(*r.world);
        REQUIRE(c.meshes.size() == 1);
        CHECK(c.meshes[0]->getVertexBuffer()->getVertexCount() == 24);
        CHECK(c.meshes[0]->getIndexBuffer(0)->getIndexCount() == 36);
        CHECK(r.defaultCamera);
        CHECK(r.defaultLight);
        REQUIRE(r.cameras.size() == 1);
        CHECK(r.world->getActiveCamera() == r.cameras[0]);
    }
}

TEST_CASE("GltfImporter: BoxTextured variants agree", "[loaders][gltf]") {
    int width = -1, height = -1, vertices = -1;
    for (const char* variant : {"BoxTextured/glTF/BoxTextured.gltf", "BoxTextured/glTF-Embedded/BoxTextured.gltf",
                                "BoxTextured/glTF-Binary/BoxTextured.glb"}) {
        const auto file = sample(variant);
        if (file.empty()) return;
        INFO(variant);
        auto r = importGltf(file);
        auto c = collect(*r.world);
        REQUIRE(c.meshes.size() == 1);
        auto app = c.meshes[0]->getAppearance(0);
        REQUIRE(app);
        auto tex = std::dynamic_pointer_cast<tessera::Texture2D>(app->getTexture(0));
        REQUIRE(tex);
        CHECK(tex->getBlending() == tessera::Texture2D::FUNC_MODULATE);
        CHECK(tex->getCoordinateSet() == 0);
        REQUIRE(c.meshes[0]->getVertexBuffer()->getTexCoords(0));
        if (width < 0) {
            width = tex->getImage()->getWidth();
            height = tex->getImage()->getHeight();
            vertices = totalVertices(c);
        }
        CHECK(tex->getImage()->getWidth() == width);
        CHECK(tex->getImage()->getHeight() == height);
        CHECK(totalVertices(c) == vertices);
    }
    CHECK(width > 0);
    CHECK(height > 0);
}

TEST_CASE("GltfImporter: BoxVertexColors stores COLOR_0 × baseColor and tracks it", "[loaders][gltf]") {
    const auto file = sample("BoxVertexColors/glTF/BoxVertexColors.gltf");
    if (file.empty()) return;
    auto r = importGltf(file);
    auto c = collect(*r.world);
    REQUIRE(c.meshes.size() == 1);
    auto vb = c.meshes[0]->getVertexBuffer();
    REQUIRE(vb->getColors());
    // No material: baseColorFactor is (1, 1, 1, 1), so the colours are COLOR_0 itself.
    const auto colors = vb->getColors()->toFloats();
    const int nc = vb->getColors()->getComponentCount();
    CHECK(colors.size() == std::size_t(24 * nc));
    for (float v : colors) {
        CHECK(v >= 0.0f);
        CHECK(v <= 1.0f);
    }
    auto mat = c.meshes[0]->getAppearance(0)->getMaterial();
    REQUIRE(mat);
    CHECK(mat->isVertexColorTrackingEnabled());
}

TEST_CASE("GltfImporter: Cameras perspective and orthographic", "[loaders][gltf]") {
    const auto file = sample("Cameras/glTF/Cameras.gltf");
    if (file.empty()) return;
    auto r = importGltf(file);
    REQUIRE(r.cameras.size() == 2);
    CHECK_FALSE(r.defaultCamera);
    const auto* p = r.cameras[0];
    CHECK(p->getProjectionType() == tessera::Camera::PERSPECTIVE);
    CHECK(p->getFovy() == Approx(0.7 * 180.0 / 3.14159265358979));
    CHECK(p->getAspectRatio() == 1.0f);
    CHECK(p->getNear() == 0.01f);
    CHECK(p->getFar() == 100.0f);
    const auto* o = r.cameras[1];
    CHECK(o->getProjectionType() == tessera::Camera::PARALLEL);
    CHECK(o->getFovy() == 2.0f);
    CHECK(o->getAspectRatio() == 1.0f);
    CHECK(o->getNear() == 0.01f);
    CHECK(o->getFar() == 100.0f);
    CHECK(r.world->getActiveCamera() == r.cameras[0]);
    // Cameras sit in their node's Group, with an identity transform of their own.
    CHECK(p->getParent()->getTranslation() == glm::vec3(0.5f, 0.5f, 3.0f));
    CHECK(p->getCompositeTransform() == glm::mat4(1.0f));
}

TEST_CASE("GltfImporter: TriangleWithoutIndices gets flat normals", "[loaders][gltf]") {
    const auto file = sample("TriangleWithoutIndices/glTF/TriangleWithoutIndices.gltf");
    if (file.empty()) return;
    auto r = importGltf(file);
    auto c = collect(*r.world);
    REQUIRE(c.meshes.size() == 1);
    auto vb = c.meshes[0]->getVertexBuffer();
    CHECK(vb->getVertexCount() == 3);
    REQUIRE(vb->getNormals());
    for (int v = 0; v < 3; ++v) CHECK(vb->getNormals()->getFloat(v, 2) == 1.0f);
    CHECK(c.meshes[0]->getIndexBuffer(0)->indices() == std::vector<std::uint32_t>{0, 1, 2});
}

TEST_CASE("GltfImporter: MultipleScenes honours scene and the option", "[loaders][gltf]") {
    const auto file = sample("MultipleScenes/glTF/MultipleScenes.gltf");
    if (file.empty()) return;
    // The file's "scene" is 1: node 1, mesh 1. Scene 0 is node 0, mesh 0.
    auto defaultResult = importGltf(file);
    auto byDefault = collect(*defaultResult.world);
    ImportOptions o;
    o.scene = 0;
    auto firstResult = importGltf(file, o);
    auto first = collect(*firstResult.world);
    REQUIRE(byDefault.meshes.size() == 1);
    REQUIRE(first.meshes.size() == 1);
    CHECK(byDefault.meshes[0]->getVertexBuffer() != first.meshes[0]->getVertexBuffer());
    CHECK(byDefault.meshes[0]->getVertexBuffer()->getVertexCount() !=
          first.meshes[0]->getVertexBuffer()->getVertexCount());
    o.scene = 2;
    CHECK_THROWS_AS(importGltf(file, o), tessera::loaders::ImportError);
}

TEST_CASE("GltfImporter: strips and fans with GL winding, lines as segments", "[loaders][gltf]") {
    auto r = importGltf(data("strip_fan.gltf"));
    auto c = collect(*r.world);
    REQUIRE(c.meshes.size() == 3);
    // GL strip: odd triangles swap their first two vertices; the provoking vertex stays last.
    CHECK(c.meshes[0]->getIndexBuffer(0)->indices() == std::vector<std::uint32_t>{0, 1, 2, 2, 1, 3, 2, 3, 4});
    CHECK(c.meshes[1]->getIndexBuffer(0)->indices() == std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3, 0, 3, 4});
    // LINES over 5 vertices: segments (0, 1) and (2, 3); vertex 4 has no partner.
    CHECK(c.meshes[2]->getIndexBuffer(0)->getPrimitiveType() == tessera::IndexBuffer::LINES);
    CHECK(c.meshes[2]->getIndexBuffer(0)->indices() == std::vector<std::uint32_t>{0, 1, 2, 3});
    bool warned = false;
    for (const auto& w : r.diagnostics.warnings)
        if (w.jsonPath == "/meshes/0/primitives/2" &&
            w.message == "LINES with 5 vertices: the last unpaired vertex is ignored")
            warned = true;
    CHECK(warned);
}

TEST_CASE("GltfImporter: pbrMetallicRoughness follows the mapping's formula", "[loaders][gltf]") {
    auto r = importGltf(data("triangle.gltf"));
    auto c = collect(*r.world);
    REQUIRE(c.meshes.size() == 1);
    auto app = c.meshes[0]->getAppearance(0);
    auto mat = app->getMaterial();
    REQUIRE(mat);
    // baseColor (0.5, 0.25, 1, 1), metallic 1, roughness 0.5, emissive (0.1, 0.2, 0.3):
    // specular = mix(0.04, baseColor, 1) × (1 − 0.5) = baseColor / 2; α = 0.25,
    // shininess = 2 / 0.0625 − 2 = 30.
    CHECK(mat->getColor(tessera::Material::DIFFUSE) == glm::vec4(0.5f, 0.25f, 1.0f, 1.0f));
    CHECK(glm::vec3(mat->getColor(tessera::Material::AMBIENT)) == glm::vec3(0.5f, 0.25f, 1.0f));
    CHECK(glm::vec3(mat->getColor(tessera::Material::EMISSIVE)) == glm::vec3(0.1f, 0.2f, 0.3f));
    CHECK(glm::vec3(mat->getColor(tessera::Material::SPECULAR)) == glm::vec3(0.25f, 0.125f, 0.5f));
    CHECK(mat->getShininess() == 30.0f);
    CHECK_FALSE(mat->isVertexColorTrackingEnabled());
    REQUIRE(app->getPolygonMode());
    CHECK(app->getPolygonMode()->getCulling() == tessera::PolygonMode::CULL_BACK);
    CHECK(app->getPolygonMode()->getWinding() == tessera::PolygonMode::WINDING_CCW);
    REQUIRE(app->getCompositingMode());
    CHECK(app->getCompositingMode()->getBlending() == tessera::CompositingMode::REPLACE);
    CHECK(c.meshes[0]->getParent()->getName() == "triangle");
}

TEST_CASE("GltfImporter: .gltf and .glb of one asset import alike", "[loaders][gltf]") {
    // The results own the worlds; collect() keeps raw pointers into them.
    const auto ra = importGltf(data("triangle.gltf"));
    const auto rb = importGltf(data("triangle.glb"));
    auto a = collect(*ra.world);
    auto b = collect(*rb.world);
    REQUIRE(a.meshes.size() == 1);
    REQUIRE(b.meshes.size() == 1);
    CHECK(a.meshes[0]->getVertexBuffer()->getPositions()->toFloats() ==
          b.meshes[0]->getVertexBuffer()->getPositions()->toFloats());
}

TEST_CASE("GltfImporter: default camera from the scene's box", "[loaders][gltf]") {
    for (float aspect : {1.0f, 0.5f, 2.0f}) {
        INFO("aspect " << aspect);
        ImportOptions o;
        o.viewportAspect = aspect;
        auto r = importGltf(data("box_no_camera.gltf"), o);
        REQUIRE(r.defaultCamera);
        REQUIRE(r.cameras.size() == 1);
        // The box [-1, 1]³ scaled by 2 and moved by (1, 2, 3): centre (1, 2, 3), r = 2√3.
        const glm::vec3 centre(1.0f, 2.0f, 3.0f);
        const double rad = 2.0 * std::sqrt(3.0);
        const double fovy = 45.0 * 3.14159265358979 / 180.0;
        const double fovx = 2.0 * std::atan(std::tan(fovy / 2.0) * aspect);
        const double f = std::min(fovy, fovx);
        const double d = rad / std::sin(f / 2.0);
        const glm::vec3 eye = centre + float(d) * glm::normalize(glm::vec3(0.0f, 0.35f, 1.0f));
        const tessera::Camera* cam = r.cameras[0];
        const glm::mat4 world = cam->getWorldTransform();
        const glm::vec3 position(world[3]);
        CHECK(position.x == Approx(eye.x).margin(1e-4));
        CHECK(position.y == Approx(eye.y).margin(1e-4));
        CHECK(position.z == Approx(eye.z).margin(1e-4));
        // It looks at the centre: −Z of the camera points from the eye to c.
        const glm::vec3 forward = -glm::normalize(glm::vec3(world[2]));
        const glm::vec3 expected = glm::normalize(centre - eye);
        CHECK(glm::dot(forward, expected) == Approx(1.0).margin(1e-5));
        CHECK(cam->getFovy() == 45.0f);
        CHECK(cam->getAspectRatio() == 0.0f);
        CHECK(cam->getNear() == Approx(0.5 * (d - rad)).epsilon(1e-5));
        CHECK(cam->getFar() == Approx(1.5 * (d + rad)).epsilon(1e-5));
    }
}

TEST_CASE("GltfImporter: ambient always, headlight only without light nodes", "[loaders][gltf]") {
    auto r = importGltf(data("box_no_camera.gltf"));
    auto c = collect(*r.world);
    REQUIRE(c.lights.size() == 2);
    CHECK(r.defaultLight);
    REQUIRE(r.headlight);
    CHECK(r.headlight->getMode() == Light::DIRECTIONAL);
    CHECK(r.headlight->getParent() == r.cameras[0]->getParent());
    int ambient = 0;
    for (auto* l : c.lights)
        if (l->getMode() == Light::AMBIENT) {
            ++ambient;
            CHECK(l->getColor() == glm::vec3(0.2f));
        }
    CHECK(ambient == 1);

    const auto file = sample("LightsPunctualLamp/glTF/LightsPunctualLamp.gltf");
    if (file.empty()) return;
    auto lamp = importGltf(file);
    auto lc = collect(*lamp.world);
    CHECK_FALSE(lamp.defaultLight);
    CHECK(lamp.headlight == nullptr);
    int omni = 0, amb = 0, other = 0;
    for (auto* l : lc.lights) {
        if (l->getMode() == Light::OMNI) {
            ++omni;
            CHECK(l->getConstantAttenuation() == 0.0f);
            CHECK(l->getLinearAttenuation() == 0.0f);
            CHECK(l->getQuadraticAttenuation() == 1.0f);
        } else if (l->getMode() == Light::AMBIENT) {
            ++amb;
        } else {
            ++other;
        }
    }
    CHECK(omni == 5);
    CHECK(amb == 1);
    CHECK(other == 0);
}

TEST_CASE("GltfImporter: unknown optional extensions are warned about once", "[loaders][gltf]") {
    auto r = importGltf(data("unknown_optional_extension.gltf"));
    int warned = 0;
    for (const auto& w : r.diagnostics.warnings) {
        if (w.jsonPath == "/extensionsUsed/0") {
            CHECK(w.message == "extension 'EXT_made_up_optional' is not supported; ignored");
            ++warned;
        }
        // TESSERA_m3g is supported (M3gExtension.cpp): no warning for it.
        CHECK(w.jsonPath != "/extensionsUsed/1");
    }
    CHECK(warned == 1);
}
