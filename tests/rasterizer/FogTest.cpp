// FogTest: GLES 1.1 §3.8 fog factors, including the defined edge cases
// (DESIGN.md promise 2): density 0 is exactly no fog, a huge density exactly
// the fog colour, LINEAR with start == end a step at `end`; never NaN.
#include "TestHelpers.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace tessera::rast;
using namespace tessera::rast::test;

namespace {

/// A full-target quad at eye depth z (orthographic: clip z = 0, eye |z| from
/// the model-view translation), colour (0.8, 0.4, 0.2, 0.6), fog colour
/// (0.1, 0.9, 0.5, 0.3). Returns pixel (2, 2).
std::array<int, 4> fogged(FogMode mode, float eyeZ, float start, float end, float density) {
    const std::vector<float> pos = rectPositions(0, 0, 4, 4, 4, 4, 0.0f);
    DrawCommand cmd = makeDraw(pos);
    setColor(cmd, 0.8f, 0.4f, 0.2f, 0.6f);
    cmd.uniforms.modelView[14] = -eyeZ; // eye z = −eyeZ, so |z_eye| = eyeZ
    cmd.uniforms.projection[14] = eyeZ; // …and back to clip z = 0
    cmd.state.fog = mode;
    cmd.uniforms.fogColor = {0.1f, 0.9f, 0.5f, 0.3f};
    cmd.uniforms.fogStart = start;
    cmd.uniforms.fogEnd = end;
    cmd.uniforms.fogDensity = density;
    Target target(4, 4, false);
    Rasterizer rast(0);
    rast.beginFrame(target.surfaces(), target.fullViewport());
    rast.draw(cmd);
    rast.finish();
    return {target.at(2, 2, 0), target.at(2, 2, 1), target.at(2, 2, 2), target.at(2, 2, 3)};
}

std::array<int, 4> mix(double f) {
    const double c[4] = {0.8, 0.4, 0.2, 0.6}, fc[3] = {0.1, 0.9, 0.5};
    std::array<int, 4> out{};
    for (int i = 0; i < 3; ++i) out[static_cast<std::size_t>(i)] = int(std::floor((f * c[i] + (1 - f) * fc[i]) * 255 + 0.5));
    out[3] = int(std::floor(0.6 * 255 + 0.5)); // fog never changes alpha
    return out;
}

} // namespace

TEST_CASE("Fog: LINEAR, EXP and EXP2 factors", "[rasterizer][fog]") {
    CHECK(fogged(FogMode::Linear, 3.0f, 1.0f, 5.0f, 1.0f) == mix(0.5));           // (5 − 3)/(5 − 1)
    CHECK(fogged(FogMode::Linear, 0.5f, 1.0f, 5.0f, 1.0f) == mix(1.0));           // clamped to 1
    CHECK(fogged(FogMode::Linear, 9.0f, 1.0f, 5.0f, 1.0f) == mix(0.0));           // clamped to 0
    CHECK(fogged(FogMode::Exp, 2.0f, 0, 1, 0.3f) == mix(std::exp(-0.6)));
    CHECK(fogged(FogMode::Exp2, 2.0f, 0, 1, 0.3f) == mix(std::exp(-0.36)));
}

TEST_CASE("Fog: edge cases give defined, finite results", "[rasterizer][fog]") {
    const float inf = std::numeric_limits<float>::infinity();
    // Density 0: exactly the unfogged colour.
    CHECK(fogged(FogMode::Exp, 7.0f, 0, 1, 0.0f) == mix(1.0));
    CHECK(fogged(FogMode::Exp2, 7.0f, 0, 1, 0.0f) == mix(1.0));
    // Huge or infinite density: exactly the fog colour.
    CHECK(fogged(FogMode::Exp, 7.0f, 0, 1, 1e30f) == mix(0.0));
    CHECK(fogged(FogMode::Exp2, 7.0f, 0, 1, inf) == mix(0.0));
    // LINEAR with start == end: a step at end.
    CHECK(fogged(FogMode::Linear, 1.9f, 2.0f, 2.0f, 1.0f) == mix(1.0));
    CHECK(fogged(FogMode::Linear, 2.0f, 2.0f, 2.0f, 1.0f) == mix(0.0));
    CHECK(fogged(FogMode::Linear, 2.5f, 2.0f, 2.0f, 1.0f) == mix(0.0));
}
