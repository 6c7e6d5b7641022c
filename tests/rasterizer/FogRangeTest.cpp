// FogRangeTest: fog over its whole range against the formulas of GLES 1.1 §3.8
// (the chapter's equations 3.10–3.12), evaluated here in double:
//     LINEAR f = (end − z)/(end − start),  EXP f = e^(−d·z),  EXP2 f = e^(−(d·z)²)
// clamped to [0, 1]; the colour becomes f·C + (1 − f)·C_fog, alpha unchanged.
//   * rast::fogFactor directly, over densities 0 … ∞ and distances 0 … ∞: never
//     NaN, exactly 1 / 0 where DESIGN.md promise 2 says so, otherwise within a
//     few float ulps of the double formula (tolerance: see closeToFormula());
//   * rendered: full-target quads at known eye depths (orthographic and
//     perspective projections built here with the glOrtho / glFrustum formulas),
//     the stored 8-bit colour within 1 LSB of round(255·(f·C + (1 − f)·C_fog)),
//     up to |z_eye| = 1e30;
//   * the distance modes: FogDistance::Radial (the distance from the eye position
//     under each pixel centre) and fogPerVertex (the vertex factors interpolated).
// LINEAR with start == end == |z_eye| found that a constant varying did not
// interpolate exactly (weights summing to 1 ± ulp): fixed, the case stays.
#include "TestHelpers.h"

#include <rasterizer/FogFunction.h>

#include <catch2/catch.hpp>

#include <random>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

using namespace tessera::rast;
using namespace tessera::rast::test;

namespace {

constexpr float INF_F = std::numeric_limits<float>::infinity();
constexpr double ULP1 = 1.0 / 16777216.0; // 2^−24: one float ulp just below 1

// ---- The formulas, in double --------------------------------------------------

/// f in double for the float inputs the rasterizer gets, with the edges defined
/// as DESIGN.md promise 2 (and FogFunction.h) define them: LINEAR with
/// start == end a step at end; a NaN product d·z (0·∞) counts as distance 0.
double formula(FogMode mode, double z, double start, double end, double d) {
    double f = 1.0;
    switch (mode) {
    case FogMode::None: return 1.0;
    case FogMode::Linear:
        if (start == end) return z < end ? 1.0 : 0.0;
        f = (end - z) / (end - start);
        break;
    case FogMode::Exp: {
        const double dz = d * z;
        f = std::isnan(dz) ? 1.0 : std::exp(-dz);
        break;
    }
    case FogMode::Exp2: {
        const double dz = d * z;
        f = std::isnan(dz) ? 1.0 : std::exp(-(dz * dz));
        break;
    }
    }
    if (std::isnan(f)) return 1.0;
    return std::clamp(f, 0.0, 1.0);
}

/// The argument x of e^(−x) (d·z or (d·z)²), 0 for LINEAR.
double exponent(FogMode mode, double z, double d) {
    const double dz = d * z;
    if (std::isnan(dz)) return 0.0;
    return mode == FogMode::Exp ? dz : mode == FogMode::Exp2 ? dz * dz : 0.0;
}

/// Tolerance of the float function against the double formula (inputs exact floats):
///   * absolute 4·2^−24 (4 ulps of values in [0.5, 1));
///   * relative, where f is a normal float: (4 + 3·x)·2^−24 with x the exponent —
///     a couple of ulps for expf and the final rounding, plus the rounding of the
///     float product d·z (≤ 1 ulp) or (d·z)² (≤ 3 ulps), magnified by the
///     condition number x of e^(−x). LINEAR's three float operations need ≤ 3 ulps.
bool closeToFormula(float got, double want, double x) {
    const double err = std::fabs(double(got) - want);
    if (err > 4.0 * ULP1) return false;
    if (want >= double(std::numeric_limits<float>::min())) return err <= want * (4.0 + 3.0 * x) * ULP1;
    return true;
}

const char* name(FogMode m) {
    switch (m) {
    case FogMode::None: return "none";
    case FogMode::Linear: return "linear";
    case FogMode::Exp: return "exp";
    case FogMode::Exp2: return "exp2";
    }
    return "?";
}

// ---- Projections (column-major, glOrtho / glFrustum) --------------------------

Mat4 ortho(double l, double r, double b, double t, double n, double f) {
    Mat4 m{};
    m[0] = float(2.0 / (r - l));
    m[5] = float(2.0 / (t - b));
    m[10] = float(-2.0 / (f - n));
    m[12] = float(-(r + l) / (r - l));
    m[13] = float(-(t + b) / (t - b));
    m[14] = float(-(f + n) / (f - n));
    m[15] = 1.0f;
    return m;
}

Mat4 frustum(double l, double r, double b, double t, double n, double f) {
    Mat4 m{};
    m[0] = float(2.0 * n / (r - l));
    m[5] = float(2.0 * n / (t - b));
    m[8] = float((r + l) / (r - l));
    m[9] = float((t + b) / (t - b));
    m[10] = float(-(f + n) / (f - n));
    m[11] = -1.0f;
    m[14] = float(-2.0 * f * n / (f - n));
    return m;
}

// ---- Rendering ----------------------------------------------------------------

constexpr double COLOR[4] = {0.8, 0.4, 0.2, 0.6};
constexpr double FOG_COLOR[4] = {0.1, 0.9, 0.5, 0.3};

struct FogSetup {
    FogMode mode = FogMode::Linear;
    float start = 20.0f, end = 70.0f, density = 1.0f / 50.0f;
    FogDistance distance = FogDistance::EyeZ;
    bool perVertex = false;
    bool perspectiveCorrection = true; ///< PipelineState::perspectiveCorrection
};

struct Scene {
    std::vector<float> positions; ///< object space (x, y, z, 1), triangles
    Mat4 modelView = IDENTITY, projection = IDENTITY;
};

Target render(const Scene& scene, const FogSetup& fog, int w, int h) {
    DrawCommand cmd = makeDraw(scene.positions);
    setColor(cmd, float(COLOR[0]), float(COLOR[1]), float(COLOR[2]), float(COLOR[3]));
    cmd.uniforms.modelView = scene.modelView;
    cmd.uniforms.projection = scene.projection;
    cmd.state.fog = fog.mode;
    cmd.state.fogDistance = fog.distance;
    cmd.state.fogPerVertex = fog.perVertex;
    cmd.state.perspectiveCorrection = fog.perspectiveCorrection;
    cmd.uniforms.fogColor = {float(FOG_COLOR[0]), float(FOG_COLOR[1]), float(FOG_COLOR[2]), float(FOG_COLOR[3])};
    cmd.uniforms.fogStart = fog.start;
    cmd.uniforms.fogEnd = fog.end;
    cmd.uniforms.fogDensity = fog.density;
    Target target(w, h, false);
    Rasterizer rast(0);
    rast.beginFrame(target.surfaces(), target.fullViewport());
    rast.draw(cmd);
    rast.finish();
    return target;
}

/// Two triangles over the object-space rectangle [x0, x1] × [y0, y1] at z = z0
/// on the x0 side and z1 on the x1 side.
std::vector<float> quad(float x0, float y0, float x1, float y1, float z0, float z1) {
    return {x0, y0, z0, 1, x1, y0, z1, 1, x1, y1, z1, 1, x0, y0, z0, 1, x1, y1, z1, 1, x0, y1, z0, 1};
}

/// A quad covering the whole target at eye depth |z_eye| = D: the object sits at
/// the origin, the model-view translates it to z_eye = −D (exact in float), and
/// glOrtho(−1, 1, −1, 1, −1, 2D + 1) puts it at NDC depth 0.
Scene flatOrthoQuad(float D) {
    Scene s;
    s.positions = quad(-1.5f, -1.5f, 1.5f, 1.5f, 0.0f, 0.0f);
    s.modelView[14] = -D;
    s.projection = ortho(-1, 1, -1, 1, -1, 2.0 * double(D) + 1.0);
    return s;
}

/// The stored value of channel c for factor f: round(255·(f·C + (1 − f)·C_fog)),
/// alpha unchanged.
int expected(double f, int c) {
    const double v = c == 3 ? COLOR[3] : f * COLOR[c] + (1.0 - f) * FOG_COLOR[c];
    return int(std::floor(v * 255.0 + 0.5));
}

/// Pixel centre (px, py) → NDC (X, Y) for a full-target viewport, y down.
void pixelNdc(int px, int py, int w, int h, double& X, double& Y) {
    X = (px + 0.5) / w * 2.0 - 1.0;
    Y = 1.0 - (py + 0.5) / h * 2.0;
}

/// Compares every pixel for which `factor` gives a value (returns false to skip)
/// within `tol` LSB; returns the largest difference, describing the worst pixel.
int worstDiff(const Target& t, const std::function<bool(int, int, double&)>& factor, std::string& where,
              int& checked) {
    int worst = 0;
    checked = 0;
    for (int y = 0; y < t.height; ++y)
        for (int x = 0; x < t.width; ++x) {
            double f = 0.0;
            if (!factor(x, y, f)) continue;
            ++checked;
            for (int c = 0; c < 4; ++c) {
                const int d = std::abs(int(t.at(x, y, c)) - expected(f, c));
                if (d > worst || (worst == 0 && where.empty())) {
                    worst = std::max(worst, d);
                    std::ostringstream os;
                    os << "pixel (" << x << ", " << y << ") channel " << c << ": stored " << int(t.at(x, y, c))
                       << ", expected " << expected(f, c) << " (f = " << f << ")";
                    where = os.str();
                }
            }
        }
    return worst;
}

#define CHECK_IMAGE(target, ...)                                                                        \
    do {                                                                                                \
        std::string where_;                                                                             \
        int checked_ = 0;                                                                               \
        const int worst_ = worstDiff((target), (__VA_ARGS__), where_, checked_);                       \
        INFO("worst " << where_ << "; " << checked_ << " pixels compared");                             \
        CHECK(checked_ > 0);                                                                            \
        CHECK(worst_ <= 1);                                                                             \
    } while (false)

const FogSetup FIGURE[3] = {
    {FogMode::Linear, 20.0f, 70.0f, 1.0f, FogDistance::EyeZ, false},
    {FogMode::Exp, 0.0f, 1.0f, 1.0f / 50.0f, FogDistance::EyeZ, false},
    {FogMode::Exp2, 0.0f, 1.0f, 1.0f / 50.0f, FogDistance::EyeZ, false},
};

double setupFormula(const FogSetup& s, double z) { return formula(s.mode, z, s.start, s.end, s.density); }

} // namespace

// =============================================================================
// rast::fogFactor directly
// =============================================================================

TEST_CASE("Fog range: EXP and EXP2 over densities 0..inf and distances 0..inf", "[rasterizer][fog-range]") {
    const float densities[] = {0.0f, 1e-30f, 1e-6f, 1.0f / 50.0f, 1.0f, 1e6f, 1e30f, INF_F};
    const float distances[] = {0.0f, 1e-30f, 1.0f, 70.0f, 1e6f, 1e30f, INF_F};
    for (FogMode mode : {FogMode::Exp, FogMode::Exp2})
        for (float d : densities)
            for (float z : distances) {
                const float got = fogFactor(mode, z, 0.0f, 1.0f, d);
                const double want = formula(mode, double(z), 0.0, 1.0, double(d));
                const double x = exponent(mode, double(z), double(d));
                INFO(name(mode) << " d = " << d << ", z = " << z << ": got " << got << ", formula " << want);
                CHECK(std::isfinite(got));
                CHECK((got >= 0.0f && got <= 1.0f));
                CHECK(closeToFormula(got, want, x));
                if (d == 0.0f) CHECK(got == 1.0f);           // density 0: exactly no fog, even at z = ∞
                if (z == 0.0f) CHECK(got == 1.0f);           // distance 0: no fog, even for d = ∞ (0·∞ = NaN)
                if (x >= 104.0) CHECK(got == 0.0f);          // e^(−104) is below half the least denormal
                if (d == 1e6f && z >= 1.0f) CHECK(got == 0.0f); // glTF mapping §3.16: the fog colour exactly
            }
}

TEST_CASE("Fog range: LINEAR at and beyond start and end", "[rasterizer][fog-range]") {
    struct Range { float start, end; };
    const Range ranges[] = {{20.0f, 70.0f}, {0.0f, 1.0f}, {1.0f, 1e6f}, {-5.0f, 5.0f}, {0.0f, 2e30f}, {1e30f, 3e30f}};
    const float distances[] = {0.0f, 1e-30f, 1.0f, 20.0f, 45.0f, 70.0f, 100.0f, 1e6f, 1e30f, INF_F};
    for (const Range& r : ranges) {
        const float edges[] = {r.start, r.end, std::nextafter(r.start, -INF_F), std::nextafter(r.start, INF_F),
                               std::nextafter(r.end, -INF_F), std::nextafter(r.end, INF_F)};
        std::vector<float> zs(std::begin(distances), std::end(distances));
        zs.insert(zs.end(), std::begin(edges), std::end(edges));
        for (float z : zs) {
            if (z < 0.0f) continue; // distances are ≥ 0
            const float got = fogFactor(FogMode::Linear, z, r.start, r.end, 1.0f);
            const double want = formula(FogMode::Linear, double(z), double(r.start), double(r.end), 1.0);
            INFO("linear " << r.start << ".." << r.end << ", z = " << z << ": got " << got << ", formula " << want);
            CHECK(std::isfinite(got));
            CHECK(closeToFormula(got, want, 0.0));
            if (z <= r.start) CHECK(got == 1.0f); // exactly 1 at and nearer than start
            if (z >= r.end) CHECK(got == 0.0f);   // exactly 0 at and beyond end
        }
    }
    // The middle: exactly representable halves.
    CHECK(fogFactor(FogMode::Linear, 45.0f, 20.0f, 70.0f, 1.0f) == 0.5f);
    CHECK(fogFactor(FogMode::Linear, 1e30f, 0.0f, 2e30f, 1.0f) == Approx(0.5).epsilon(1e-6));
}

TEST_CASE("Fog range: LINEAR with start == end is a step at end", "[rasterizer][fog-range]") {
    for (float e : {0.0f, 1.0f, 70.0f, 1e30f}) {
        INFO("start = end = " << e);
        if (e > 0.0f) {
            CHECK(fogFactor(FogMode::Linear, 0.0f, e, e, 1.0f) == 1.0f);
            CHECK(fogFactor(FogMode::Linear, std::nextafter(e, 0.0f), e, e, 1.0f) == 1.0f); // nearer: no fog
        }
        CHECK(fogFactor(FogMode::Linear, e, e, e, 1.0f) == 0.0f); // at end: full fog
        CHECK(fogFactor(FogMode::Linear, std::nextafter(e, INF_F), e, e, 1.0f) == 0.0f);
        CHECK(fogFactor(FogMode::Linear, INF_F, e, e, 1.0f) == 0.0f);
    }
}

TEST_CASE("Fog range: LINEAR with start > end is reversed", "[rasterizer][fog-range]") {
    // f = (20 − z)/(20 − 70) = (z − 20)/50: full fog near the eye, none far away.
    const float zs[] = {0.0f, 19.0f, 20.0f, 30.0f, 45.0f, 69.0f, 70.0f, 100.0f, 1e30f, INF_F};
    for (float z : zs) {
        const float got = fogFactor(FogMode::Linear, z, 70.0f, 20.0f, 1.0f);
        const double want = formula(FogMode::Linear, double(z), 70.0, 20.0, 1.0);
        INFO("linear 70..20, z = " << z << ": got " << got << ", formula " << want);
        CHECK(closeToFormula(got, want, 0.0));
        if (z <= 20.0f) CHECK(got == 0.0f);
        if (z >= 70.0f) CHECK(got == 1.0f);
    }
    CHECK(fogFactor(FogMode::Linear, 45.0f, 70.0f, 20.0f, 1.0f) == 0.5f);
}

TEST_CASE("Fog range: FogMode::None is no fog", "[rasterizer][fog-range]") {
    for (float z : {0.0f, 70.0f, 1e30f, INF_F}) CHECK(fogFactor(FogMode::None, z, 20.0f, 70.0f, INF_F) == 1.0f);
}

// =============================================================================
// Rendered
// =============================================================================

TEST_CASE("Fog range: rendered quads at known eye depths, each mode", "[rasterizer][fog-range]") {
    const float depths[] = {0.0f, 1.0f, 19.5f, 20.0f, 35.0f, 50.0f, 69.5f, 70.0f, 85.0f, 100.0f, 1e6f, 1e30f};
    for (const FogSetup& fog : FIGURE)
        for (float D : depths) {
            INFO(name(fog.mode) << " at |z_eye| = " << D);
            const Target t = render(flatOrthoQuad(D), fog, 8, 8);
            const double f = setupFormula(fog, double(D));
            CHECK_IMAGE(t, [&](int, int, double& out) { out = f; return true; });
        }
}

TEST_CASE("Fog range: rendered extremes are finite and exact", "[rasterizer][fog-range]") {
    auto exactly = [](const Target& t, double f) {
        int bad = 0;
        for (int y = 0; y < t.height; ++y)
            for (int x = 0; x < t.width; ++x)
                for (int c = 0; c < 4; ++c) bad += int(t.at(x, y, c)) != expected(f, c);
        return bad;
    };
    SECTION("density 1e6: exactly the fog colour (alpha unchanged)") {
        for (FogMode mode : {FogMode::Exp, FogMode::Exp2})
            for (float D : {1e-3f, 1.0f, 70.0f, 1e6f, 1e30f}) {
                INFO(name(mode) << " at |z_eye| = " << D);
                CHECK(exactly(render(flatOrthoQuad(D), {mode, 0, 1, 1e6f, FogDistance::EyeZ, false}, 8, 8), 0.0) == 0);
            }
    }
    SECTION("density 0: exactly the unfogged colour") {
        for (FogMode mode : {FogMode::Exp, FogMode::Exp2})
            for (float D : {0.0f, 70.0f, 1e30f}) {
                INFO(name(mode) << " at |z_eye| = " << D);
                CHECK(exactly(render(flatOrthoQuad(D), {mode, 0, 1, 0.0f, FogDistance::EyeZ, false}, 8, 8), 1.0) == 0);
            }
    }
    SECTION("|z_eye| = 1e30 with d = 1e-30 and LINEAR 0..2e30: the middle of the curves") {
        const FogSetup setups[] = {{FogMode::Exp, 0, 1, 1e-30f, FogDistance::EyeZ, false},
                                   {FogMode::Exp2, 0, 1, 1e-30f, FogDistance::EyeZ, false},
                                   {FogMode::Linear, 0.0f, 2e30f, 1.0f, FogDistance::EyeZ, false},
                                   {FogMode::Linear, 0.0f, 1e30f, 1.0f, FogDistance::EyeZ, false},
                                   {FogMode::Linear, 1e30f, 1.5e30f, 1.0f, FogDistance::EyeZ, false}};
        for (const FogSetup& fog : setups) {
            INFO(name(fog.mode) << " start " << fog.start << " end " << fog.end << " d " << fog.density);
            const double f = setupFormula(fog, double(1e30f));
            CHECK_IMAGE(render(flatOrthoQuad(1e30f), fog, 8, 8), [&](int, int, double& out) { out = f; return true; });
        }
    }
}

TEST_CASE("Fog range: LINEAR with start == end == |z_eye|: full fog on every pixel", "[rasterizer][fog-range]") {
    // The step of promise 2 at exactly its edge: a quad whose every vertex is at
    // |z_eye| = end must be fogged everywhere ("full fog at and beyond end").
    // Interpolated as b0·v0 + b1·v1 + b2·v2 with float weights that do not sum to
    // exactly 1, a constant distance came out an ulp short at some pixels, which
    // then got no fog at all (a speckle); now v0 + b1·(v1 − v0) + b2·(v2 − v0).
    for (float D : {2.0f, 70.0f, 1e30f})
        for (bool perspective : {true, false}) {
            INFO("start = end = |z_eye| = " << D << (perspective ? ", perspective-correct" : ", screen-linear"));
            const FogSetup fog{FogMode::Linear, D, D, 1.0f, FogDistance::EyeZ, false, perspective};
            CHECK_IMAGE(render(flatOrthoQuad(D), fog, 8, 8), [](int, int, double& out) { out = 0.0; return true; });
        }
}

namespace {

/// A floor y_eye = −10 seen through glFrustum(−1, 1, −1, 1, 1, 200): from
/// z_eye = −1.5 to −150, wide enough to cover every column. Under the pixel
/// centre (X, Y), Y < 0, it is the eye point s·(X, Y, −1) with s = 10/|Y| — the
/// distance changes non-linearly across the screen, so this needs the
/// perspective-correct interpolation of the eye distance / position.
Scene floorScene() {
    Scene s;
    s.positions = {-300, -10, -1.5f, 1, 300, -10, -1.5f, 1, 300, -10, -150, 1,
                   -300, -10, -1.5f, 1, 300, -10, -150, 1, -300, -10, -150, 1};
    s.projection = frustum(-1, 1, -1, 1, 1, 200);
    return s;
}

/// The eye point under pixel centre (px, py) on the floor; false off the floor
/// (with a margin of a few pixels from its far edge).
bool floorPoint(int px, int py, int w, int h, double& ex, double& ey, double& ez) {
    double X, Y;
    pixelNdc(px, py, w, h, X, Y);
    if (Y >= 0.0) return false;
    const double s = 10.0 / -Y;
    if (s > 140.0 || s < 2.0) return false;
    ex = X * s;
    ey = Y * s;
    ez = -s;
    return true;
}

} // namespace

TEST_CASE("Fog range: a perspective floor, per fragment from |z_eye|", "[rasterizer][fog-range]") {
    constexpr int W = 64, H = 64;
    for (const FogSetup& fog : FIGURE) {
        INFO(name(fog.mode));
        const Target t = render(floorScene(), fog, W, H);
        CHECK_IMAGE(t, [&](int x, int y, double& out) {
            double ex, ey, ez;
            if (!floorPoint(x, y, W, H, ex, ey, ez)) return false;
            out = setupFormula(fog, std::fabs(ez));
            return true;
        });
    }
}

TEST_CASE("Fog range: a floor reaching behind the eye, clipped at the near plane", "[rasterizer][fog-range]") {
    // The same floor, but from z_eye = +100 (behind the eye) to −150: the clipper
    // makes new vertices at the near plane between vertices on both sides of the
    // eye. |z_eye| interpolated there (instead of z_eye, then |·|) fogged the
    // floor right in front of the camera as if it were 100 away.
    constexpr int W = 64, H = 64;
    Scene scene = floorScene();
    scene.positions = {-300, -10, 100, 1, 300, -10, 100, 1, 300, -10, -150, 1,
                       -300, -10, 100, 1, 300, -10, -150, 1, -300, -10, -150, 1};
    for (const FogSetup& fog : FIGURE) {
        INFO(name(fog.mode));
        const Target t = render(scene, fog, W, H);
        CHECK_IMAGE(t, [&](int x, int y, double& out) {
            double ex, ey, ez;
            if (!floorPoint(x, y, W, H, ex, ey, ez)) return false;
            out = setupFormula(fog, std::fabs(ez));
            return true;
        });
    }
}

// ---- The distance modes (PipelineState::fogDistance, fogPerVertex) ------------

namespace {

/// A quad facing the eye at z_eye = −40 under glFrustum(−1, 1, −1, 1, 1, 100),
/// larger than the view: under pixel centre (X, Y) the eye point is 40·(X, Y, −1),
/// |z_eye| = 40 everywhere, the radial distance 40·√(1 + X² + Y²) (40 … 69.3).
Scene frontalScene() {
    Scene s;
    s.positions = quad(-50, -50, 50, 50, -40, -40);
    s.projection = frustum(-1, 1, -1, 1, 1, 100);
    return s;
}

double frontalRadial(int px, int py, int w, int h) {
    double X, Y;
    pixelNdc(px, py, w, h, X, Y);
    return 40.0 * std::sqrt(1.0 + X * X + Y * Y);
}

} // namespace

TEST_CASE("Fog range: radial distance fogs off-axis pixels more than |z_eye|", "[rasterizer][fog-range]") {
    constexpr int W = 32, H = 32;
    for (FogSetup fog : FIGURE) {
        INFO(name(fog.mode));
        const Target eyeZ = render(frontalScene(), fog, W, H);
        fog.distance = FogDistance::Radial;
        const Target radial = render(frontalScene(), fog, W, H);
        CHECK_IMAGE(eyeZ, [&](int, int, double& out) { out = setupFormula(fog, 40.0); return true; });
        CHECK_IMAGE(radial, [&](int x, int y, double& out) {
            out = setupFormula(fog, frontalRadial(x, y, W, H));
            return true;
        });
        // Off axis (a corner) more fog: green goes towards the fog's 0.9, red towards 0.1.
        CHECK(int(radial.at(0, 0, 1)) >= int(eyeZ.at(0, 0, 1)) + 10);
        CHECK(int(radial.at(0, 0, 0)) <= int(eyeZ.at(0, 0, 0)) - 10);
        // On the axis (the four centre pixels, |X|, |Y| = 1/32) the two agree.
        CHECK(std::abs(int(radial.at(W / 2, H / 2, 1)) - int(eyeZ.at(W / 2, H / 2, 1))) <= 1);
    }
}

TEST_CASE("Fog range: radial distance on a perspective floor", "[rasterizer][fog-range]") {
    constexpr int W = 64, H = 64;
    for (FogSetup fog : FIGURE) {
        fog.distance = FogDistance::Radial;
        INFO(name(fog.mode));
        const Target t = render(floorScene(), fog, W, H);
        CHECK_IMAGE(t, [&](int x, int y, double& out) {
            double ex, ey, ez;
            if (!floorPoint(x, y, W, H, ex, ey, ez)) return false;
            out = setupFormula(fog, std::sqrt(ex * ex + ey * ey + ez * ez));
            return true;
        });
    }
}

TEST_CASE("Fog range: radial distance at |z_eye| = 1e30 (squares beyond float)", "[rasterizer][fog-range]") {
    // The eye x, y are within ±1 of the axis: the radial distance is 1e30 to float
    // precision, but its square overflows float.
    const FogSetup setups[] = {{FogMode::Exp, 0, 1, 1e-30f, FogDistance::Radial, false},
                               {FogMode::Exp2, 0, 1, 1e-30f, FogDistance::Radial, false},
                               {FogMode::Linear, 0.0f, 2e30f, 1.0f, FogDistance::Radial, false},
                               {FogMode::Exp, 0, 1, 1e6f, FogDistance::Radial, false}};
    for (const FogSetup& fog : setups) {
        INFO(name(fog.mode) << " d " << fog.density);
        const double f = setupFormula(fog, double(1e30f));
        CHECK_IMAGE(render(flatOrthoQuad(1e30f), fog, 8, 8), [&](int, int, double& out) { out = f; return true; });
    }
}

TEST_CASE("Fog range: per-vertex fog on a flat-depth quad is the formula", "[rasterizer][fog-range]") {
    // Every vertex at the same |z_eye|: per-vertex and per-fragment agree.
    for (FogSetup fog : FIGURE)
        for (float D : {0.0f, 20.0f, 45.0f, 70.0f, 100.0f, 1e30f}) {
            fog.perVertex = true;
            INFO(name(fog.mode) << " per vertex at |z_eye| = " << D);
            const double f = setupFormula(fog, double(D));
            CHECK_IMAGE(render(flatOrthoQuad(D), fog, 8, 8), [&](int, int, double& out) { out = f; return true; });
        }
}

TEST_CASE("Fog range: per-vertex fog interpolates the vertex factors", "[rasterizer][fog-range]") {
    // A quad over the whole target, orthographic (w = 1: screen-linear and
    // perspective-correct interpolation agree), its left edge at z_eye = 0 and its
    // right edge at −100: under the pixel centre at t = (px + 0.5)/W across,
    // |z_eye| = 100·t. The vertices straddle start and end (20, 70).
    //   per fragment: f(100·t)
    //   per vertex:   (1 − t)·f(0) + t·f(100) — the vertex factors interpolated
    //                 (LINEAR: 1 − t; EXP: 1 − t·(1 − e^−2); EXP2: 1 − t·(1 − e^−4))
    constexpr int W = 64, H = 4;
    Scene s;
    s.positions = quad(-1, -1, 1, 1, 0.0f, -100.0f);
    s.projection = ortho(-1, 1, -1, 1, -1, 201);
    for (FogSetup fog : FIGURE) {
        INFO(name(fog.mode));
        const Target perFragment = render(s, fog, W, H);
        fog.perVertex = true;
        const Target perVertex = render(s, fog, W, H);
        const double f0 = setupFormula(fog, 0.0), f1 = setupFormula(fog, 100.0);
        auto t = [&](int x) { return (x + 0.5) / W; };
        auto pf = [&](int x) { return setupFormula(fog, 100.0 * t(x)); };
        auto pv = [&](int x) { return (1 - t(x)) * f0 + t(x) * f1; };
        CHECK_IMAGE(perFragment, [&](int x, int, double& out) { out = pf(x); return true; });
        CHECK_IMAGE(perVertex, [&](int x, int, double& out) { out = pv(x); return true; });
        // Right next to the vertices (t = 1/128, 127/128) both are within a
        // fraction of an LSB of the formula at the vertex.
        for (int x : {0, W - 1})
            for (int c = 0; c < 3; ++c)
                CHECK(std::abs(int(perVertex.at(x, 1, c)) - int(perFragment.at(x, 1, c))) <= 2);
        // In the middle they differ; where the green channels differ most, per
        // fragment vs per vertex: LINEAR t ≈ 0.70 (|z| ≈ 70): 0 vs 0.30; EXP
        // t ≈ 0.41: 0.437 vs 0.642; EXP2 t ≈ 0.65: 0.186 vs 0.363 — 22 to 38 LSB.
        int xMax = 0;
        for (int x = 0; x < W; ++x)
            if (std::abs(expected(pv(x), 1) - expected(pf(x), 1)) > std::abs(expected(pv(xMax), 1) - expected(pf(xMax), 1)))
                xMax = x;
        const int want = std::abs(expected(pv(xMax), 1) - expected(pf(xMax), 1));
        INFO("t = " << t(xMax) << ": per fragment f = " << pf(xMax) << ", per vertex f = " << pv(xMax));
        CHECK(want >= 15);
        CHECK(std::abs(int(perVertex.at(xMax, 1, 1)) - int(perFragment.at(xMax, 1, 1))) >= want - 2);
    }
}

TEST_CASE("Fog range: per-vertex radial fog uses the vertex distances", "[rasterizer][fog-range]") {
    // glOrtho(−30, 30, −30, 30, …) with a quad at z_eye = −40 exactly over the view:
    // every vertex at radial distance √(30² + 30² + 40²) = √3400 ≈ 58.3, so per vertex
    // the factor is f(√3400) everywhere; per fragment f(√(x² + y² + 40²)).
    constexpr int W = 32, H = 32;
    Scene s;
    s.positions = quad(-30, -30, 30, 30, -40, -40);
    s.projection = ortho(-30, 30, -30, 30, -1, 100);
    for (FogSetup fog : FIGURE) {
        fog.distance = FogDistance::Radial;
        INFO(name(fog.mode));
        const Target perFragment = render(s, fog, W, H);
        fog.perVertex = true;
        const Target perVertex = render(s, fog, W, H);
        CHECK_IMAGE(perVertex, [&](int, int, double& out) { out = setupFormula(fog, std::sqrt(3400.0)); return true; });
        CHECK_IMAGE(perFragment, [&](int x, int y, double& out) {
            double X, Y;
            pixelNdc(x, y, W, H, X, Y);
            out = setupFormula(fog, std::sqrt(900.0 * (X * X + Y * Y) + 1600.0));
            return true;
        });
    }
}

TEST_CASE("FogRange: fogExp is e^x within one float rounding, 1 at 0, 0 far below, the same everywhere",
          "[rasterizer][fog]") {
    CHECK(fogExp(0.0f) == 1.0f);
    CHECK(fogExp(-0.0f) == 1.0f);
    // Against double precision: |fogExp(x) − e^x| ≤ ½ ulp of the float result,
    // plus the series' 10⁻¹³, over the normal range of the result.
    std::mt19937 rng(9);
    for (int i = 0; i < 200000; ++i) {
        const float x = -std::uniform_real_distribution<float>(0.0f, 87.0f)(rng);
        const double exact = std::exp(static_cast<double>(x));
        const float got = fogExp(x);
        const double halfUlp = 0.5 * (std::nextafter(static_cast<float>(exact), HUGE_VALF) - static_cast<float>(exact));
        REQUIRE(std::fabs(static_cast<double>(got) - exact) <= halfUlp * 1.0001 + exact * 1e-13);
    }
    CHECK(fogExp(-200.0f) == 0.0f);
    CHECK(fogExp(-HUGE_VALF) == 0.0f);
    CHECK(fogExp(100.0f) == HUGE_VALF);
    CHECK(std::isnan(fogExp(std::nanf(""))));
}
