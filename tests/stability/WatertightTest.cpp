// WatertightTest: shared-edge fans of 2, 3, 10, 100 and 1000 triangles around
// interior points, points on the viewport boundary and random sub-pixel
// positions, drawn with additive blending (ONE, ONE; 1/255 per triangle): every
// covered pixel must be exactly 1 and the union equal to the exact reference.
#include "StabilityHelpers.h"

#include <catch2/catch.hpp>

#include <random>

using namespace tessera::stability;

TEST_CASE("Watertight: fans are covered exactly once, union = reference", "[stability][watertight]") {
    const std::uint32_t seed = 4242;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    struct Centre {
        const char* name;
        double x, y;
        bool random;
    };
    const Centre centres[] = {
        {"interior", 127.3, 121.6, false},      {"pixel centre", 100.5, 140.5, false},
        {"left boundary", 0.0, 97.25, false},   {"top-right corner", 256.0, 0.0, false},
        {"bottom boundary", 171.125, 256.0, false}, {"random sub-pixel", 0, 0, true},
    };
    for (const int n : {2, 3, 10, 100, 1000}) {
        for (const Centre& c : centres) {
            DYNAMIC_SECTION(n << " triangles around " << c.name) {
                INFO("seed " << seed);
                const double cx = c.random ? 60 + 136 * unit(rng) : c.x;
                const double cy = c.random ? 60 + 136 * unit(rng) : c.y;
                const double radius = 90 + 60 * unit(rng), phase = 6.283185307179586 * unit(rng);
                const bool closed = n >= 3;
                // Rim vertices at random sub-pixel radii, in angular order; an open
                // fan (n = 2) spans half a turn.
                std::vector<FixedPoint> pts = {fixedPx(cx, cy)};
                const int rim = closed ? n : n + 1;
                for (int k = 0; k < rim; ++k) {
                    const double a = phase + (closed ? 6.283185307179586 : 3.141592653589793) * k / n;
                    const double r = radius * (0.8 + 0.2 * unit(rng));
                    pts.push_back(fixedPx(cx + r * std::cos(a), cy + r * std::sin(a)));
                }
                std::vector<std::uint32_t> idx = {0};
                for (int k = 0; k < rim; ++k) idx.push_back(static_cast<std::uint32_t>(k + 1));
                if (closed) idx.push_back(1);
                std::vector<FixedPoint> list;
                for (std::size_t k = 1; k + 1 < idx.size(); ++k)
                    list.insert(list.end(), {pts[0], pts[idx[k]], pts[idx[k + 1]]});

                std::vector<float> pos;
                for (const FixedPoint& p : pts) pushFixed(pos, p);
                DrawCommand cmd = makeDraw(pos, Primitive::TriangleFan);
                cmd.indices = idx.data();
                cmd.indexCount = static_cast<int>(idx.size());
                makeAdditive(cmd);
                const Frame f = render({cmd}, n >= 100 ? 2 : 0);
                const CoverageMap expected = referenceCoverage(list);
                INFO(diffCoverage(f.coverage(), expected));
                CHECK(f.coverage() == expected);
                CHECK(f.coverage().maxCount() == 1);
                CHECK(expected.covered() > 0);
            }
        }
    }
}
