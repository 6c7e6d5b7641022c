// LightingTest: per-vertex lighting against a double-precision evaluation of
// the GLES 1.1 lighting equation (§2.12.1) written here from the spec. The
// geometry is chosen so that every vertex of the triangle receives the same
// light (a directional light, or a point/spot light on the axis of an
// equilateral triangle facing it), so every covered pixel must show the
// reference colour, within 1 LSB (float vs double).
#include "TestHelpers.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace tessera::rast;
using namespace tessera::rast::test;

namespace {

using D3 = std::array<double, 3>;

double dot(const D3& a, const D3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
D3 unit(const D3& v) {
    const double l = std::sqrt(dot(v, v));
    return l > 0 ? D3{v[0] / l, v[1] / l, v[2] / l} : D3{0, 0, 0};
}

/// c = e + a_cm·a_cs + Σ att·spot·(a_cm·a_l + max(n·VP, 0)·d_cm·d_l + f·max(n·ĥ, 0)^s·s_cm·s_l)
std::array<double, 4> reference(const Uniforms& u, int lightCount, bool localViewer, const D3& V, const D3& n,
                                const Vec4* colorMaterial) {
    const MaterialParams& m = u.material;
    const Vec4& acm = colorMaterial ? *colorMaterial : m.ambient;
    const Vec4& dcm = colorMaterial ? *colorMaterial : m.diffuse;
    std::array<double, 4> c{};
    for (int k = 0; k < 3; ++k) c[k] = m.emission[k] + double(acm[k]) * u.lightModelAmbient[k];
    for (int i = 0; i < lightCount; ++i) {
        const LightParams& L = u.lights[static_cast<std::size_t>(i)];
        D3 vp;
        double att = 1;
        if (L.position[3] != 0) {
            const D3 toLight = {L.position[0] / L.position[3] - V[0], L.position[1] / L.position[3] - V[1],
                                L.position[2] / L.position[3] - V[2]};
            const double d = std::sqrt(dot(toLight, toLight));
            att = 1.0 / (L.constantAttenuation + L.linearAttenuation * d + L.quadraticAttenuation * d * d);
            vp = unit(toLight);
        } else {
            vp = unit({L.position[0], L.position[1], L.position[2]});
        }
        double spot = 1;
        if (L.spotCutoff != 180.0f) {
            const D3 sd = unit({L.spotDirection[0], L.spotDirection[1], L.spotDirection[2]});
            const double cosA = -dot(vp, sd); // the cone test on the unclamped cosine
            spot = cosA >= std::cos(L.spotCutoff * M_PI / 180.0) ? std::pow(std::max(cosA, 0.0), L.spotExponent) : 0.0;
        }
        const double ndl = std::max(dot(n, vp), 0.0);
        D3 h = localViewer ? unit({-V[0], -V[1], -V[2]}) : D3{0, 0, 1};
        h = unit({vp[0] + h[0], vp[1] + h[1], vp[2] + h[2]});
        const double f = ndl != 0 ? 1 : 0;
        const double spec = f * std::pow(std::max(dot(n, h), 0.0), m.shininess);
        for (int k = 0; k < 3; ++k)
            c[k] += att * spot *
                    (double(acm[k]) * L.ambient[k] + ndl * double(dcm[k]) * L.diffuse[k] +
                     spec * double(m.specular[k]) * L.specular[k]);
    }
    c[3] = dcm[3];
    for (double& v : c) v = std::clamp(v, 0.0, 1.0);
    return c;
}

constexpr int S = 32;

/// Equilateral triangle of circumradius 3 centred on (0, 0, −5) in eye space,
/// drawn through an orthographic projection of x, y ∈ [−2, 2].
struct Scene {
    std::vector<float> pos;
    DrawCommand cmd;
    explicit Scene(bool reversed) {
        const double r = 3.0;
        pos.assign(12, 1.0f);
        for (std::size_t k = 0; k < 3; ++k) {
            const std::size_t kk = reversed ? 2 - k : k;
            const double a = M_PI / 2 + double(kk) * 2 * M_PI / 3;
            pos[4 * k] = float(r * std::cos(a));
            pos[4 * k + 1] = float(r * std::sin(a));
            pos[4 * k + 2] = -5.0f;
        }
        cmd = makeDraw(pos);
        cmd.uniforms.projection = {0.5f, 0, 0, 0, 0, 0.5f, 0, 0, 0, 0, -0.2f, 0, 0, 0, -1, 1};
        cmd.state.lighting = true;
        cmd.uniforms.material.ambient = {0.2f, 0.3f, 0.4f, 1};
        cmd.uniforms.material.diffuse = {0.6f, 0.5f, 0.4f, 0.7f};
        cmd.uniforms.material.specular = {0.9f, 0.8f, 0.7f, 1};
        cmd.uniforms.material.emission = {0.05f, 0.02f, 0.01f, 1};
        cmd.uniforms.material.shininess = 20;
        cmd.uniforms.lightModelAmbient = {0.1f, 0.05f, 0.15f, 1};
    }
    D3 vertex0() const { return {pos[0], pos[1], pos[2]}; }
};

void renderAndCompare(const DrawCommand& cmd, const std::array<double, 4>& expected) {
    Target target(S, S, false);
    Rasterizer rast(1);
    rast.beginFrame(target.surfaces(), target.fullViewport());
    rast.draw(cmd);
    rast.finish();
    int checked = 0;
    for (int y = 0; y < S; ++y)
        for (int x = 0; x < S; ++x) {
            // Pixels near the centre: well inside the triangle's incircle.
            const double ex = (x + 0.5) / S * 4 - 2, ey = 2 - (y + 0.5) / S * 4;
            if (ex * ex + ey * ey > 1.0) continue;
            ++checked;
            for (int c = 0; c < 4; ++c) {
                INFO("pixel " << x << "," << y << " channel " << c << " expected " << expected[c] * 255);
                REQUIRE(std::abs(int(target.at(x, y, c)) - expected[c] * 255.0) <= 1.0);
            }
        }
    REQUIRE(checked > 100);
}

} // namespace

TEST_CASE("Lighting: directional light with specular matches the GLES equation", "[rasterizer][lighting]") {
    // Infinite viewer: VP and ĥ are the same at every vertex. (A local viewer
    // is covered by the point-light case, where the geometry keeps it uniform.)
    Scene s(false);
    LightParams& L = s.cmd.uniforms.lights[0];
    L.position = {0.3f, 0.4f, 0.866f, 0};
    L.ambient = {0.1f, 0.2f, 0.1f, 1};
    L.diffuse = {0.8f, 0.7f, 0.6f, 1};
    L.specular = {0.5f, 0.5f, 0.5f, 1};
    s.cmd.state.lightCount = 1;
    renderAndCompare(s.cmd, reference(s.cmd.uniforms, 1, false, s.vertex0(), {0, 0, 1}, nullptr));
}

TEST_CASE("Lighting: attenuated point light on the axis, infinite and local viewer", "[rasterizer][lighting]") {
    for (bool local : {false, true}) {
        Scene s(false);
        LightParams& L = s.cmd.uniforms.lights[0];
        L.position = {0, 0, -2, 1};
        L.ambient = {0.05f, 0.05f, 0.05f, 1};
        L.diffuse = {0.9f, 0.9f, 0.8f, 1};
        L.specular = {0.7f, 0.6f, 0.5f, 1};
        L.constantAttenuation = 0.5f;
        L.linearAttenuation = 0.2f;
        L.quadraticAttenuation = 0.05f;
        s.cmd.state.lightCount = 1;
        s.cmd.state.localViewer = local;
        INFO("local viewer " << local);
        renderAndCompare(s.cmd, reference(s.cmd.uniforms, 1, local, s.vertex0(), {0, 0, 1}, nullptr));
    }
}

TEST_CASE("Lighting: spot light inside and outside its cone, plus a second light", "[rasterizer][lighting]") {
    for (float cutoff : {60.0f, 30.0f}) {
        Scene s(false);
        LightParams& L = s.cmd.uniforms.lights[0];
        L.position = {0, 0, -2, 1};
        L.diffuse = {1, 0.8f, 0.6f, 1};
        L.specular = {0.4f, 0.4f, 0.4f, 1};
        L.spotDirection = {0, 0, -2}; // normalised by the rasterizer
        L.spotCutoff = cutoff;       // vertices are 45° off the axis
        L.spotExponent = 4;
        LightParams& L2 = s.cmd.uniforms.lights[1];
        L2.position = {-1, 0, 1, 0};
        L2.diffuse = {0.2f, 0.3f, 0.1f, 1};
        s.cmd.state.lightCount = 2;
        INFO("cutoff " << cutoff);
        renderAndCompare(s.cmd, reference(s.cmd.uniforms, 2, false, s.vertex0(), {0, 0, 1}, nullptr));
    }
}

TEST_CASE("Lighting: a 90° spot lights its half-space only; a point behind it stays dark", "[rasterizer][lighting]") {
    // GL's cone test is (−VP · s) ≥ cos(cutoff); at 90° a point behind the light
    // (cosine −1) is outside, whatever the exponent (0^0 must not light it).
    // The light is 2 in front of the triangle; the vertices are 56° off the axis
    // when it points at the triangle (lit), 124° when it points away (dark).
    for (float exponent : {0.0f, 2.0f})
        for (bool towards : {true, false}) {
            Scene s(false);
            LightParams& L = s.cmd.uniforms.lights[0];
            L.position = {0, 0, -3.0f, 1};
            L.diffuse = {1, 1, 1, 1};
            L.spotDirection = {0, 0, towards ? -1.0f : 1.0f};
            L.spotCutoff = 90.0f;
            L.spotExponent = exponent;
            s.cmd.state.lightCount = 1;
            s.cmd.uniforms.material.ambient = {0, 0, 0, 1};
            s.cmd.uniforms.lightModelAmbient = {0, 0, 0, 1};
            INFO("exponent " << exponent << (towards ? ", pointing at the triangle" : ", pointing away"));
            const auto expected = reference(s.cmd.uniforms, 1, false, s.vertex0(), {0, 0, 1}, nullptr);
            CHECK((expected[0] > 0.1) == towards);
            renderAndCompare(s.cmd, reference(s.cmd.uniforms, 1, false, s.vertex0(), {0, 0, 1}, nullptr));
        }
}

TEST_CASE("Lighting: colour material, normal matrix and two-sided back faces", "[rasterizer][lighting]") {
    SECTION("colorMaterial replaces ambient and diffuse by the vertex colour") {
        Scene s(false);
        s.cmd.uniforms.lights[0].position = {0.2f, -0.3f, 1, 0};
        s.cmd.uniforms.lights[0].diffuse = {0.9f, 0.9f, 0.9f, 1};
        s.cmd.uniforms.lights[0].ambient = {0.3f, 0.3f, 0.3f, 1};
        s.cmd.state.lightCount = 1;
        s.cmd.state.colorMaterial = true;
        const Vec4 vc = {0.3f, 0.9f, 0.5f, 0.4f};
        s.cmd.uniforms.color = vc;
        renderAndCompare(s.cmd, reference(s.cmd.uniforms, 1, false, s.vertex0(), {0, 0, 1}, &vc));
    }
    SECTION("normals use the inverse transpose of a non-uniform model-view") {
        Scene s(false);
        // Scale x by 0.5 and y by 2 (positions pre-scaled to compensate); the normal
        // (0.3, 0.2, 0.9) becomes normalise(0.3/0.5, 0.2/2, 0.9).
        s.cmd.uniforms.modelView = {0.5f, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
        for (std::size_t i = 0; i < 3; ++i) { // pre-scale so the eye-space triangle is unchanged
            s.pos[4 * i] *= 2.0f;
            s.pos[4 * i + 1] *= 0.5f;
        }
        s.cmd.uniforms.normal = {0.3f, 0.2f, 0.9f};
        s.cmd.uniforms.lights[0].position = {0.5f, 0.1f, 1, 0};
        s.cmd.uniforms.lights[0].diffuse = {1, 1, 1, 1};
        s.cmd.uniforms.lights[0].specular = {1, 1, 1, 1};
        s.cmd.state.lightCount = 1;
        const D3 n = unit({0.3 / 0.5, 0.2 / 2.0, 0.9});
        renderAndCompare(s.cmd, reference(s.cmd.uniforms, 1, false, s.vertex0(), n, nullptr));
    }
    SECTION("a back face takes the colour lit with -n") {
        Scene s(true); // clockwise in GL: back-facing
        s.cmd.uniforms.lights[0].position = {0, 0, -1, 0}; // shines on the back side only
        s.cmd.uniforms.lights[0].diffuse = {0.7f, 0.6f, 0.5f, 1};
        s.cmd.state.lightCount = 1;
        s.cmd.state.twoSidedLighting = true;
        renderAndCompare(s.cmd, reference(s.cmd.uniforms, 1, false, s.vertex0(), {0, 0, -1}, nullptr));
        s.cmd.state.twoSidedLighting = false; // one-sided: the front colour, unlit by this light
        renderAndCompare(s.cmd, reference(s.cmd.uniforms, 1, false, s.vertex0(), {0, 0, 1}, nullptr));
    }
}

TEST_CASE("Lighting: a zero normal stays zero with GL_NORMALIZE", "[rasterizer][lighting]") {
    Scene s(false);
    s.cmd.uniforms.normal = {0, 0, 0};
    s.cmd.uniforms.lights[0].position = {0, 0, 1, 0};
    s.cmd.uniforms.lights[0].diffuse = {1, 1, 1, 1};
    s.cmd.uniforms.lights[0].specular = {1, 1, 1, 1};
    s.cmd.state.lightCount = 1;
    // n = 0: no diffuse, f = 0 so no specular; only emission and ambient terms.
    renderAndCompare(s.cmd, reference(s.cmd.uniforms, 1, false, s.vertex0(), {0, 0, 0}, nullptr));
}
