// Helpers of the exporter tests: a node-by-node comparison of two Worlds (names,
// transforms, node state, vertex and index data as the engine uses them,
// appearances, textures with their image pixels and filters, cameras, lights),
// reported with Catch CHECKs naming the path; and a 128×128 render through
// Graphics3D for pixel-for-pixel comparisons.
#pragma once

#include <engine/Graphics3D.h>
#include <engine/Group.h>
#include <engine/Light.h>
#include <engine/Mesh.h>
#include <engine/MorphingMesh.h>
#include <engine/World.h>

#include <catch2/catch.hpp>

#include <string>
#include <typeinfo>

namespace loaders_test {

/// The value the engine uses: array value × scale + bias (positions, texture coordinates);
/// a fourth component (colours' alpha) has no bias.
inline std::vector<float> usedValues(const tessera::VertexArray* a, float scale, const glm::vec3& bias) {
    std::vector<float> out;
    if (!a) return out;
    for (int v = 0; v < a->getVertexCount(); ++v)
        for (int c = 0; c < a->getComponentCount(); ++c)
            out.push_back(a->getFloat(v, c) * scale + (c < 3 ? bias[c] : 0.0f));
    return out;
}

inline void compareTexture(const tessera::Texture* a, const tessera::Texture* b) {
    REQUIRE((a == nullptr) == (b == nullptr));
    if (!a) return;
    CHECK(a->getBlending() == b->getBlending());
    CHECK(a->getMinFilter() == b->getMinFilter());
    CHECK(a->getMagFilter() == b->getMagFilter());
    CHECK(a->getWrappingS() == b->getWrappingS());
    CHECK(a->getWrappingT() == b->getWrappingT());
    CHECK(a->getCoordinateSet() == b->getCoordinateSet());
    CHECK(a->getCoordinateGeneration() == b->getCoordinateGeneration());
    CHECK(a->getCompositeTransform() == b->getCompositeTransform());
    auto* a2 = dynamic_cast<const tessera::Texture2D*>(a);
    auto* b2 = dynamic_cast<const tessera::Texture2D*>(b);
    REQUIRE((a2 == nullptr) == (b2 == nullptr));
    if (!a2) return;
    const auto& ia = *a2->getImage();
    const auto& ib = *b2->getImage();
    CHECK(ia.getFormat() == ib.getFormat());
    CHECK(ia.getWidth() == ib.getWidth());
    CHECK(ia.getHeight() == ib.getHeight());
    CHECK(ia.pixels() == ib.pixels());
}

inline void compareAppearance(const tessera::Appearance* a, const tessera::Appearance* b) {
    REQUIRE((a == nullptr) == (b == nullptr));
    if (!a) return;
    CHECK(a->getName() == b->getName());
    CHECK(a->getLayer() == b->getLayer());
    const auto* ma = a->getMaterial().get();
    const auto* mb = b->getMaterial().get();
    REQUIRE((ma == nullptr) == (mb == nullptr));
    if (ma) {
        using M = tessera::Material;
        for (M::Target t : {M::AMBIENT, M::DIFFUSE, M::EMISSIVE, M::SPECULAR}) {
            INFO("material colour " << int(t));
            CHECK(ma->getColor(t) == mb->getColor(t));
        }
        CHECK(ma->getShininess() == mb->getShininess());
        CHECK(ma->isVertexColorTrackingEnabled() == mb->isVertexColorTrackingEnabled());
    }
    const auto* ca = a->getCompositingMode().get();
    const auto* cb = b->getCompositingMode().get();
    REQUIRE((ca == nullptr) == (cb == nullptr));
    if (ca) {
        CHECK(ca->getBlending() == cb->getBlending());
        CHECK(ca->getAlphaThreshold() == cb->getAlphaThreshold());
        CHECK(ca->isDepthWriteEnabled() == cb->isDepthWriteEnabled());
        CHECK(ca->isDepthTestEnabled() == cb->isDepthTestEnabled());
        CHECK((ca->getBlender() == nullptr) == (cb->getBlender() == nullptr));
        CHECK((ca->getStencil() == nullptr) == (cb->getStencil() == nullptr));
    }
    const auto* pa = a->getPolygonMode().get();
    const auto* pb = b->getPolygonMode().get();
    REQUIRE((pa == nullptr) == (pb == nullptr));
    if (pa) {
        CHECK(pa->getCulling() == pb->getCulling());
        CHECK(pa->getWinding() == pb->getWinding());
        CHECK(pa->getShading() == pb->getShading());
        CHECK(pa->isTwoSidedLightingEnabled() == pb->isTwoSidedLightingEnabled());
    }
    for (int u = 0; u < tessera::Appearance::MAX_TEXTURE_UNITS; ++u) {
        INFO("texture unit " << u);
        compareTexture(a->getTexture(u).get(), b->getTexture(u).get());
    }
}

/// The floats of `x` and `y` within `margin` of each other, element by element.
inline void requireClose(const std::vector<float>& x, const std::vector<float>& y, double margin) {
    REQUIRE(x.size() == y.size());
    for (std::size_t i = 0; i < x.size(); ++i) CHECK(x[i] == Approx(y[i]).margin(margin));
}

/// Morph targets as the engine uses them (the base's scale and bias on the target's
/// positions, M3G's blend) and the weights, within 1e-5: the exporter writes
/// displacements T − B, which the importer adds back to B, a rounding each way.
inline void compareMorph(const tessera::MorphingMesh& a, const tessera::MorphingMesh& b) {
    REQUIRE(a.getMorphTargetCount() == b.getMorphTargetCount());
    requireClose(a.getWeights(), b.getWeights(), 1e-6);
    const auto &ba = *a.getVertexBuffer(), &bb = *b.getVertexBuffer();
    for (int t = 0; t < a.getMorphTargetCount(); ++t) {
        INFO("morph target " << t);
        const auto &ta = *a.getMorphTarget(t), &tb = *b.getMorphTarget(t);
        requireClose(usedValues(ta.getPositions().get(), ba.getPositionScale(), ba.getPositionBias()),
                     usedValues(tb.getPositions().get(), bb.getPositionScale(), bb.getPositionBias()), 1e-5);
        requireClose(usedValues(ta.getNormals().get(), 1.0f, glm::vec3(0.0f)),
                     usedValues(tb.getNormals().get(), 1.0f, glm::vec3(0.0f)), 1e-5);
    }
}

inline void compareMesh(const tessera::Mesh& a, const tessera::Mesh& b) {
    if (auto* m = dynamic_cast<const tessera::MorphingMesh*>(&a))
        compareMorph(*m, dynamic_cast<const tessera::MorphingMesh&>(b));
    const auto& va = *a.getVertexBuffer();
    const auto& vb = *b.getVertexBuffer();
    CHECK(va.getVertexCount() == vb.getVertexCount());
    CHECK(usedValues(va.getPositions().get(), va.getPositionScale(), va.getPositionBias()) ==
          usedValues(vb.getPositions().get(), vb.getPositionScale(), vb.getPositionBias()));
    CHECK(usedValues(va.getNormals().get(), 1.0f, glm::vec3(0.0f)) ==
          usedValues(vb.getNormals().get(), 1.0f, glm::vec3(0.0f)));
    // Colours exactly: the exporter writes COLOR_0 as floats under baseColorFactor 1.
    CHECK(usedValues(va.getColors().get(), 1.0f, glm::vec3(0.0f)) ==
          usedValues(vb.getColors().get(), 1.0f, glm::vec3(0.0f)));
    CHECK(va.getDefaultColor() == vb.getDefaultColor());
    for (int u = 0; u < tessera::VertexBuffer::MAX_TEXTURE_UNITS; ++u) {
        INFO("texture coordinates " << u);
        CHECK(usedValues(va.getTexCoords(u).get(), va.getTexCoordScale(u), va.getTexCoordBias(u)) ==
              usedValues(vb.getTexCoords(u).get(), vb.getTexCoordScale(u), vb.getTexCoordBias(u)));
    }
    REQUIRE(a.getSubmeshCount() == b.getSubmeshCount());
    for (int k = 0; k < a.getSubmeshCount(); ++k) {
        INFO("submesh " << k);
        CHECK(a.getIndexBuffer(k)->indices() == b.getIndexBuffer(k)->indices());
        compareAppearance(a.getAppearance(k).get(), b.getAppearance(k).get());
    }
}

inline void compareNodes(const tessera::Node& a, const tessera::Node& b, const std::string& path) {
    INFO("node " << path << " '" << a.getName() << "'");
    REQUIRE(std::string(typeid(a).name()) == typeid(b).name());
    CHECK(a.getName() == b.getName());
    const glm::mat4 ma = a.getCompositeTransform(), mb = b.getCompositeTransform();
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) CHECK(ma[c][r] == Approx(mb[c][r]).margin(1e-6));
    CHECK(a.getAlphaFactor() == b.getAlphaFactor());
    CHECK(a.isRenderingEnabled() == b.isRenderingEnabled());
    CHECK(a.isPickingEnabled() == b.isPickingEnabled());
    CHECK(a.getScope() == b.getScope());
    if (auto* m = dynamic_cast<const tessera::Mesh*>(&a)) compareMesh(*m, static_cast<const tessera::Mesh&>(b));
    if (auto* c = dynamic_cast<const tessera::Camera*>(&a)) {
        auto& d = static_cast<const tessera::Camera&>(b);
        CHECK(c->getProjectionType() == d.getProjectionType());
        CHECK(c->getFovy() == d.getFovy());
        CHECK(c->getAspectRatio() == d.getAspectRatio());
        CHECK(c->getNear() == d.getNear());
        CHECK(c->getFar() == d.getFar());
    }
    if (auto* l = dynamic_cast<const tessera::Light*>(&a)) {
        auto& m = static_cast<const tessera::Light&>(b);
        CHECK(l->getMode() == m.getMode());
        CHECK(l->getColor() == m.getColor());
        CHECK(l->getIntensity() == m.getIntensity());
        CHECK(l->getConstantAttenuation() == m.getConstantAttenuation());
        CHECK(l->getLinearAttenuation() == m.getLinearAttenuation());
        CHECK(l->getQuadraticAttenuation() == m.getQuadraticAttenuation());
        CHECK(l->getSpotAngle() == m.getSpotAngle());
        CHECK(l->getSpotExponent() == m.getSpotExponent());
    }
    if (auto* g = dynamic_cast<const tessera::Group*>(&a)) {
        auto& h = static_cast<const tessera::Group&>(b);
        REQUIRE(g->getChildCount() == h.getChildCount());
        for (int i = 0; i < g->getChildCount(); ++i)
            compareNodes(*g->getChild(i), *h.getChild(i), path + "/" + std::to_string(i));
    }
}

/// Index of the active camera in traversal order (−1: none), to compare worlds by.
inline int activeCameraIndex(const tessera::World& w) {
    int index = 0, found = -1;
    std::function<void(const tessera::Node&)> walk = [&](const tessera::Node& n) {
        if (auto* c = dynamic_cast<const tessera::Camera*>(&n)) {
            if (c == w.getActiveCamera()) found = index;
            ++index;
        }
        if (auto* g = dynamic_cast<const tessera::Group*>(&n))
            for (const auto& child : g->children()) walk(*child);
    };
    walk(w);
    return found;
}

inline tessera::Ref<tessera::Image2D> render128(tessera::World& world) {
    auto image = std::make_shared<tessera::Image2D>(tessera::Image2D::RGBA, 128, 128);
    tessera::Graphics3D g3d(1);
    g3d.bindTarget(*image);
    g3d.render(world);
    g3d.releaseTarget();
    return image;
}

/// Pixels that differ between two equally sized images.
inline int differingPixels(const tessera::Image2D& a, const tessera::Image2D& b) {
    int n = 0;
    const auto& pa = a.pixels();
    const auto& pb = b.pixels();
    for (std::size_t i = 0; i + 3 < pa.size(); i += 4)
        if (pa[i] != pb[i] || pa[i + 1] != pb[i + 1] || pa[i + 2] != pb[i + 2] || pa[i + 3] != pb[i + 3]) ++n;
    return n;
}

} // namespace loaders_test
