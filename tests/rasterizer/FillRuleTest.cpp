// FillRuleTest: the rasterizer's coverage against the independent, deliberately
// simple int64 reference of tests/support/ReferenceRasterizer.h (snap to 1/256,
// pixel centres, top-left rule written from its geometric definition). Triangles are drawn with additive blending
// (ONE, ONE) at 1/255 each, so every pixel's red byte is the number of
// triangles covering it: shared edges must give exactly 1, never 0 or 2.
#include "TestHelpers.h"
#include "support/ReferenceRasterizer.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

using namespace tessera::rast;
using namespace tessera::rast::test;

namespace {

constexpr int W = 256, H = 256;

using Pt = tessera::test::FixedPoint; // window coordinates in 1/256 pixel, y down

std::int64_t orient(Pt a, Pt b, Pt p) { return tessera::test::doubledArea(a, b, p); }

/// Reference coverage: adds 1 to every pixel whose centre the triangle owns
/// (support/ReferenceRasterizer.h: the top-left rule from its geometric definition).
void referenceRaster(Pt a, Pt b, Pt c, tessera::test::CoverageMap& counts) {
    tessera::test::rasterizeExact(a, b, c, {0, 0, W - 1, H - 1}, counts);
}

struct Mesh {
    std::vector<Pt> points;
    std::vector<std::uint32_t> indices; // triangle list
};

/// Renders the mesh's triangles with the rasterizer, additive 1/255 each.
std::vector<int> renderCounts(const Mesh& mesh, int threads, Primitive prim = Primitive::Triangles) {
    std::vector<float> pos;
    for (const Pt& p : mesh.points) {
        // Exact in float: p/256 pixels → NDC = p/32768 − 1 (dyadic, < 2^24).
        pos.push_back(static_cast<float>(static_cast<double>(p.x) / (128.0 * W) - 1.0));
        pos.push_back(static_cast<float>(1.0 - static_cast<double>(p.y) / (128.0 * H)));
        pos.push_back(0.0f);
        pos.push_back(1.0f);
    }
    DrawCommand cmd = makeDraw(pos, prim);
    cmd.indices = mesh.indices.data();
    cmd.indexCount = static_cast<int>(mesh.indices.size());
    cmd.state.blend.enabled = true;
    cmd.state.blend.srcColor = cmd.state.blend.srcAlpha = BlendFactor::One;
    cmd.state.blend.dstColor = cmd.state.blend.dstAlpha = BlendFactor::One;
    setColor(cmd, 1.0f / 255, 1.0f / 255, 1.0f / 255, 1.0f / 255);

    Target target(W, H, false);
    Rasterizer rast(threads);
    rast.beginFrame(target.surfaces(), target.fullViewport());
    rast.clear({});
    rast.draw(cmd);
    rast.finish();
    std::vector<int> counts(static_cast<std::size_t>(W * H));
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) counts[static_cast<std::size_t>(y * W + x)] = target.at(x, y, 0);
    return counts;
}

std::vector<int> referenceCounts(const Mesh& mesh, const std::vector<std::uint32_t>& triangleList) {
    tessera::test::CoverageMap map(W, H);
    for (std::size_t i = 0; i + 2 < triangleList.size(); i += 3)
        referenceRaster(mesh.points[triangleList[i]], mesh.points[triangleList[i + 1]],
                        mesh.points[triangleList[i + 2]], map);
    std::vector<int> counts(static_cast<std::size_t>(W * H), 0);
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) counts[static_cast<std::size_t>(y * W + x)] = map.at(x, y);
    return counts;
}

/// Compares exactly; reports the first mismatch.
void requireSameCounts(const std::vector<int>& actual, const std::vector<int>& expected) {
    int mismatches = 0, firstX = -1, firstY = -1, a = 0, e = 0;
    for (int i = 0; i < W * H; ++i)
        if (actual[static_cast<std::size_t>(i)] != expected[static_cast<std::size_t>(i)]) {
            if (mismatches++ == 0) {
                firstX = i % W;
                firstY = i / W;
                a = actual[static_cast<std::size_t>(i)];
                e = expected[static_cast<std::size_t>(i)];
            }
        }
    INFO("first mismatch at (" << firstX << ", " << firstY << "): got " << a << ", expected " << e);
    REQUIRE(mismatches == 0);
}

/// Pixel centre strictly inside the convex polygon `outline` (either winding).
bool strictlyInside(const std::vector<Pt>& outline, Pt p) {
    bool pos = true, neg = true;
    for (std::size_t i = 0; i < outline.size(); ++i) {
        const std::int64_t e = orient(outline[i], outline[(i + 1) % outline.size()], p);
        pos = pos && e > 0;
        neg = neg && e < 0;
    }
    return pos || neg;
}

bool strictlyOutside(const std::vector<Pt>& outline, Pt p) {
    // For a convex polygon: outside iff some edge has p strictly on its outer side.
    std::int64_t sign = 0;
    for (std::size_t i = 0; i < outline.size() && sign == 0; ++i) {
        const std::size_t j = (i + 1) % outline.size(), k = (i + 2) % outline.size();
        sign = orient(outline[i], outline[j], outline[k]);
    }
    for (std::size_t i = 0; i < outline.size(); ++i) {
        const std::int64_t e = orient(outline[i], outline[(i + 1) % outline.size()], p);
        if ((sign > 0 && e < 0) || (sign < 0 && e > 0)) return true;
    }
    return false;
}

void checkUnion(const std::vector<int>& counts, const std::vector<Pt>& outline) {
    int bad = 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const Pt p{x * 256 + 128, y * 256 + 128};
            const int c = counts[static_cast<std::size_t>(y * W + x)];
            if (c > 1) ++bad;                                  // drawn twice
            if (strictlyInside(outline, p) && c != 1) ++bad;   // hole
            if (strictlyOutside(outline, p) && c != 0) ++bad;  // leak
        }
    REQUIRE(bad == 0);
}

Pt snapPx(double x, double y) { return tessera::test::snapWindow(x, y); }

} // namespace

TEST_CASE("FillRule: fans around an interior point cover every pixel exactly once", "[rasterizer][fillrule]") {
    const int sizes[] = {2, 7, 64, 1000};
    std::mt19937 rng(1234);
    std::uniform_real_distribution<double> jitter(-0.5, 0.5), phase(0.0, 6.283185307179586);
    for (int n : sizes) {
        for (int rep = 0; rep < 3; ++rep) {
            DYNAMIC_SECTION("fan of " << n << " triangles, variant " << rep) {
                const double cx = 128.0 + jitter(rng) * 7, cy = 127.0 + jitter(rng) * 7;
                const double ph = phase(rng), radius = 100.0 + 10 * jitter(rng);
                Mesh mesh;
                mesh.points.push_back(snapPx(cx, cy));
                // n == 2 is an open fan over a half disc; otherwise a closed one.
                const int rim = n == 2 ? 3 : n;
                const double span = n == 2 ? 3.141592653589793 : 6.283185307179586;
                for (int k = 0; k < rim; ++k) {
                    const double a = ph + span * k / (n == 2 ? 2 : n);
                    mesh.points.push_back(snapPx(cx + radius * std::cos(a), cy + radius * std::sin(a)));
                }
                // As a TriangleFan: centre, rim…, and the first rim vertex again.
                mesh.indices.push_back(0);
                for (int k = 0; k < rim; ++k) mesh.indices.push_back(static_cast<std::uint32_t>(k + 1));
                if (n != 2) mesh.indices.push_back(1);
                std::vector<std::uint32_t> list;
                for (std::size_t k = 1; k + 1 < mesh.indices.size(); ++k) {
                    list.push_back(0);
                    list.push_back(mesh.indices[k]);
                    list.push_back(mesh.indices[k + 1]);
                }
                const std::vector<int> expected = referenceCounts(mesh, list);
                const std::vector<int> actual = renderCounts(mesh, 2, Primitive::TriangleFan);
                requireSameCounts(actual, expected);
                std::vector<Pt> outline;
                if (n == 2) outline = {mesh.points[0], mesh.points[1], mesh.points[2], mesh.points[3]};
                else outline.assign(mesh.points.begin() + 1, mesh.points.end());
                checkUnion(expected, outline);
            }
        }
    }
}

TEST_CASE("FillRule: jittered grid of split quads is watertight", "[rasterizer][fillrule]") {
    std::mt19937 rng(99);
    // ±0.2 cell keeps every quad convex (a corner moves less than half its
    // distance to the opposite diagonal), so both diagonals split it cleanly.
    std::uniform_real_distribution<double> jitter(-0.2, 0.2);
    std::uniform_int_distribution<int> coin(0, 1);
    for (int cells : {3, 16, 37}) {
        DYNAMIC_SECTION(cells << "x" << cells << " cells") {
            const double x0 = 16.3, y0 = 20.7, x1 = 241.1, y1 = 236.9;
            const double cw = (x1 - x0) / cells, ch = (y1 - y0) / cells;
            Mesh mesh;
            for (int j = 0; j <= cells; ++j)
                for (int i = 0; i <= cells; ++i) {
                    const bool interior = i > 0 && j > 0 && i < cells && j < cells;
                    const double x = x0 + cw * (i + (interior ? jitter(rng) : 0.0));
                    const double y = y0 + ch * (j + (interior ? jitter(rng) : 0.0));
                    mesh.points.push_back(snapPx(x, y));
                }
            auto id = [&](int i, int j) { return static_cast<std::uint32_t>(j * (cells + 1) + i); };
            for (int j = 0; j < cells; ++j)
                for (int i = 0; i < cells; ++i) {
                    std::uint32_t a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
                    std::uint32_t t[6];
                    if (coin(rng)) {
                        const std::uint32_t tt[6] = {a, b, c, a, c, d};
                        std::copy(tt, tt + 6, t);
                    } else {
                        const std::uint32_t tt[6] = {a, b, d, b, c, d};
                        std::copy(tt, tt + 6, t);
                    }
                    for (int k = 0; k < 2; ++k) {
                        if (coin(rng)) std::swap(t[3 * k + 1], t[3 * k + 2]); // random winding
                        for (int m = 0; m < 3; ++m) mesh.indices.push_back(t[3 * k + m]);
                    }
                }
            const std::vector<int> expected = referenceCounts(mesh, mesh.indices);
            requireSameCounts(renderCounts(mesh, 2), expected);
            const std::vector<Pt> outline = {mesh.points[id(0, 0)], mesh.points[id(cells, 0)],
                                             mesh.points[id(cells, cells)], mesh.points[id(0, cells)]};
            checkUnion(expected, outline);
        }
    }
}

TEST_CASE("FillRule: axis-aligned shared edges through pixel centres", "[rasterizer][fillrule]") {
    // Vertices exactly on pixel centres, so every horizontal and vertical edge
    // passes through a row or column of centres: the tie-breaking case.
    Mesh mesh;
    const int cells = 12, step = 17; // pixels between grid lines
    for (int j = 0; j <= cells; ++j)
        for (int i = 0; i <= cells; ++i)
            mesh.points.push_back({(20 + i * step) * 256 + 128, (18 + j * step) * 256 + 128});
    auto id = [&](int i, int j) { return static_cast<std::uint32_t>(j * (cells + 1) + i); };
    for (int j = 0; j < cells; ++j)
        for (int i = 0; i < cells; ++i) {
            const std::uint32_t a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
            if ((i + j) % 2) {
                for (std::uint32_t v : {a, b, c, a, c, d}) mesh.indices.push_back(v);
            } else {
                for (std::uint32_t v : {a, d, b, b, d, c}) mesh.indices.push_back(v);
            }
        }
    // A pinwheel of four right triangles meeting at one pixel centre.
    const std::uint32_t base = static_cast<std::uint32_t>(mesh.points.size());
    const Pt centre{240 * 256 + 128, 240 * 256 + 128};
    mesh.points.push_back(centre);
    mesh.points.push_back({centre.x + 9 * 256, centre.y});
    mesh.points.push_back({centre.x, centre.y + 9 * 256});
    mesh.points.push_back({centre.x - 9 * 256, centre.y});
    mesh.points.push_back({centre.x, centre.y - 9 * 256});
    for (std::uint32_t k = 0; k < 4; ++k) {
        mesh.indices.push_back(base);
        mesh.indices.push_back(base + 1 + k);
        mesh.indices.push_back(base + 1 + (k + 1) % 4);
    }
    const std::vector<int> expected = referenceCounts(mesh, mesh.indices);
    const std::vector<int> actual = renderCounts(mesh, 0);
    requireSameCounts(actual, expected);
    CHECK(actual[static_cast<std::size_t>(240 * W + 240)] == 1); // the shared centre pixel
    const std::vector<Pt> outline = {mesh.points[id(0, 0)], mesh.points[id(cells, 0)],
                                     mesh.points[id(cells, cells)], mesh.points[id(0, cells)]};
    // Union check on the grid only (the pinwheel lies outside it).
    int holes = 0, doubles = 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const int c = actual[static_cast<std::size_t>(y * W + x)];
            if (c > 1) ++doubles;
            if (strictlyInside(outline, {x * 256 + 128, y * 256 + 128}) && c != 1) ++holes;
        }
    CHECK(doubles == 0);
    CHECK(holes == 0);
}

TEST_CASE("FillRule: top-left rule on a single pixel-aligned square", "[rasterizer][fillrule]") {
    // A 4×4-pixel square whose corners are pixel centres: the centres on its top
    // and left edges belong to it, those on the bottom and right do not, so it
    // covers exactly 4 × 4 pixels starting at its top-left corner.
    Mesh mesh;
    mesh.points = {{10 * 256 + 128, 10 * 256 + 128}, {14 * 256 + 128, 10 * 256 + 128},
                   {14 * 256 + 128, 14 * 256 + 128}, {10 * 256 + 128, 14 * 256 + 128}};
    mesh.indices = {0, 1, 2, 0, 2, 3};
    const std::vector<int> actual = renderCounts(mesh, 1);
    for (int y = 8; y < 17; ++y)
        for (int x = 8; x < 17; ++x) {
            const int want = (x >= 10 && x < 14 && y >= 10 && y < 14) ? 1 : 0;
            INFO("pixel " << x << ", " << y);
            REQUIRE(actual[static_cast<std::size_t>(y * W + x)] == want);
        }
}
