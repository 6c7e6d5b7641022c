// InterpolationTest: a floor receding from w = 0.1 to w = 100 (1000:1) drawn as
// a grid with a colour gradient along and across it. Each pixel's colour is
// compared with a double-precision perspective-correct evaluation (§3.5.1,
// eq. 3.7) at the pixel centre over the same snapped triangle, and its depth with
// the screen-linear reference. Coverage must equal the exact reference.
//
// Bound: the library evaluates λ = E/(2A) exactly in double, then b = λ/w and the
// weighted sum in float (≤ ~4 ulp, < 1e-6 absolute for values in [0, 1]); the
// 8-bit conversion can therefore differ from the rounded reference only when
// the exact value is within 1e-6 of a rounding boundary: ≤ 1 LSB, asserted.
#include "StabilityHelpers.h"

#include <catch2/catch.hpp>

using namespace tessera::stability;
using tessera::test::WindowVertex;

TEST_CASE("Interpolation: perspective floor with w from 0.1 to 100 is within 1 LSB", "[stability][interpolation]") {
    const Mat4 proj = perspective(60.0, 1.0, 0.05, 200.0);
    const double f = 1.0 / std::tan(3.14159265358979323846 / 6.0);
    const double h = 0.95 * 0.1 / f; // the near edge at NDC y = −0.95
    const double k = 0.45 / f;       // x_ndc = f·X/|Z| ∈ [−0.45, 0.45]
    const int cols = 12, rows = 24;
    std::vector<float> pos, col;
    for (int j = 0; j <= rows; ++j) {
        const double z = 0.1 * std::pow(1000.0, static_cast<double>(j) / rows); // |Z| = w
        for (int i = 0; i <= cols; ++i) {
            const double u = -1.0 + 2.0 * i / cols;
            const auto X = static_cast<float>(k * z * u), Zf = static_cast<float>(-z);
            pos.insert(pos.end(), {X, static_cast<float>(-h), Zf, 1.0f});
            // Linear functions of the floor point: red along, green across.
            col.insert(col.end(), {static_cast<float>((z - 0.1) / 99.9), static_cast<float>(0.5 + X / (2 * k * 100.0)),
                                   0.0f, 1.0f});
        }
    }
    std::vector<std::uint32_t> idx;
    for (int j = 0; j < rows; ++j)
        for (int i = 0; i < cols; ++i) {
            const auto a = static_cast<std::uint32_t>(j * (cols + 1) + i), b = a + 1,
                       c = a + static_cast<std::uint32_t>(cols + 1), d = c + 1;
            idx.insert(idx.end(), {a, b, d, a, d, c});
        }
    DrawCommand cmd = makeDraw(pos);
    cmd.uniforms.projection = proj;
    cmd.vertices.color = {col.data(), 4, 0};
    cmd.indices = idx.data();
    cmd.indexCount = static_cast<int>(idx.size());
    recordDepth(cmd);
    const int threads = GENERATE(0, 2);
    const Frame fr = render({cmd}, threads);
    REQUIRE(fr.stats.trianglesClipped == 0);

    // Reference: the same float clip positions (the vertex stage's arithmetic),
    // snapped by the reference's viewport transform.
    std::vector<WindowVertex> wv;
    for (std::size_t v = 0; v * 4 < pos.size(); ++v) {
        const Clip4 c = transform(proj, {pos[4 * v], pos[4 * v + 1], pos[4 * v + 2], pos[4 * v + 3]});
        wv.push_back(tessera::test::clipToWindow(c, fullViewport()));
    }
    CoverageMap expected(W, H);
    long compared = 0, oneLsb[2] = {0, 0}, badColor = 0, badDepth = 0;
    double maxDepthErr = 0;
    for (std::size_t t = 0; t < idx.size(); t += 3) {
        const WindowVertex& A = wv[idx[t]];
        const WindowVertex& B = wv[idx[t + 1]];
        const WindowVertex& C = wv[idx[t + 2]];
        tessera::test::rasterizeExact(A.p, B.p, C.p, {0, 0, W - 1, H - 1}, expected);
        for (int y = 0; y < H; ++y) {
            const std::int64_t cy = y * 256 + 128;
            if (cy < std::min({A.p.y, B.p.y, C.p.y}) || cy > std::max({A.p.y, B.p.y, C.p.y})) continue;
            for (int x = 0; x < W; ++x) {
                if (!tessera::test::ownsPixel(A.p, B.p, C.p, x, y)) continue;
                ++compared;
                for (int ch = 0; ch < 2; ++ch) {
                    const std::array<double, 3> vals = {col[4 * idx[t] + static_cast<std::size_t>(ch)],
                                                        col[4 * idx[t + 1] + static_cast<std::size_t>(ch)],
                                                        col[4 * idx[t + 2] + static_cast<std::size_t>(ch)]};
                    const double v = std::clamp(tessera::test::perspectiveAt(A, B, C, vals, x, y), 0.0, 1.0);
                    const int want = static_cast<int>(std::floor(v * 255.0 + 0.5));
                    const int got = fr.target.at(x, y, ch);
                    if (std::abs(got - want) == 1) ++oneLsb[ch];
                    if (std::abs(got - want) > 1) ++badColor;
                }
                const double zerr = std::abs(fr.target.depthAt(x, y) - tessera::test::depthAt(A, B, C, x, y));
                maxDepthErr = std::max(maxDepthErr, zerr);
                if (zerr > 0x1p-23) ++badDepth;
            }
        }
    }
    INFO("pixels compared " << compared << ", 1-LSB differences red " << oneLsb[0] << " green " << oneLsb[1]
                            << ", max depth error " << maxDepthErr);
    CHECK(fr.stats.fragmentsWritten == static_cast<std::uint64_t>(expected.covered()));
    CHECK(expected.maxCount() == 1);
    CHECK(compared == expected.covered());
    CHECK(compared > 10000);
    CHECK(badColor == 0);
    CHECK(badDepth == 0);
    // Rounding ties are rare: at most 1 % of the channels differ by one.
    CHECK(oneLsb[0] + oneLsb[1] <= compared / 50);
}
