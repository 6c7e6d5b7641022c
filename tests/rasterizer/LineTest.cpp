// LineTest: GLES 1.1 lines (§3.4). Tessera rasterizes every line — width 1
// included — as §3.4.2's parallelogram: x-major segments (|Δx| ≥ |Δy|) widened
// vertically, y-major ones horizontally, by round(width), with the triangle fill
// rule on the parallelogram's edges (src/primitive/PointLineSetup.h). The
// reference here is that definition evaluated directly in doubles: a pixel is
// covered iff its centre lies strictly inside the parallelogram. The endpoints
// are chosen off the pixel grid (fractions 1/8, 1/4, 3/8) so that no centre is
// ever on an edge and the fill rule's tie-breaking never matters.
#include "TestHelpers.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <set>
#include <utility>

using namespace tessera::rast;
using namespace tessera::rast::test;

namespace {

constexpr int N = 32;
using PixelSet = std::set<std::pair<int, int>>;

struct P {
    double x, y;
};

/// §3.4.2's parallelogram of segment a → b with integer width w.
PixelSet reference(P a, P b, int w) {
    PixelSet out;
    const double dx = b.x - a.x, dy = b.y - a.y;
    const bool xMajor = std::fabs(dx) >= std::fabs(dy);
    for (int py = 0; py < N; ++py)
        for (int px = 0; px < N; ++px) {
            const double cx = px + 0.5, cy = py + 0.5;
            bool in;
            if (xMajor) {
                const double yl = a.y + (cx - a.x) * dy / dx;
                in = cx > std::min(a.x, b.x) && cx < std::max(a.x, b.x) && std::fabs(cy - yl) < w / 2.0;
            } else {
                const double xl = a.x + (cy - a.y) * dx / dy;
                in = cy > std::min(a.y, b.y) && cy < std::max(a.y, b.y) && std::fabs(cx - xl) < w / 2.0;
            }
            // The endpoints are chosen so that no centre is on the boundary.
            const double along = xMajor ? std::min(std::fabs(cx - a.x), std::fabs(cx - b.x))
                                        : std::min(std::fabs(cy - a.y), std::fabs(cy - b.y));
            const double across = xMajor ? std::fabs(std::fabs(cy - (a.y + (cx - a.x) * dy / dx)) - w / 2.0)
                                         : std::fabs(std::fabs(cx - (a.x + (cy - a.y) * dx / dy)) - w / 2.0);
            REQUIRE(along > 1e-9);
            REQUIRE(across > 1e-9);
            if (in) out.insert({px, py});
        }
    return out;
}

PixelSet covered(const Target& t, int channel = 0) {
    PixelSet s;
    for (int y = 0; y < t.height; ++y)
        for (int x = 0; x < t.width; ++x)
            if (t.at(x, y, channel) != 0) s.insert({x, y});
    return s;
}

std::vector<float> clipPositions(const std::vector<P>& pts) {
    std::vector<float> pos;
    for (const P& p : pts) {
        float x, y;
        windowToClip(p.x, p.y, N, N, x, y);
        pos.insert(pos.end(), {x, y, 0.0f, 1.0f});
    }
    return pos;
}

/// Renders `pts` as `prim` with additive blending of 0.2 (= 51 per draw) in red.
Target renderLines(const std::vector<P>& pts, Primitive prim, float width) {
    Target target(N, N);
    Rasterizer rast(0);
    rast.beginFrame(target.surfaces(), target.fullViewport());
    rast.clear({});
    const std::vector<float> pos = clipPositions(pts);
    DrawCommand cmd = makeDraw(pos, prim);
    setColor(cmd, 0.2f, 0, 0, 1);
    cmd.uniforms.lineWidth = width;
    cmd.state.blend.enabled = true;
    cmd.state.blend.srcColor = cmd.state.blend.srcAlpha = BlendFactor::One;
    cmd.state.blend.dstColor = cmd.state.blend.dstAlpha = BlendFactor::One;
    rast.draw(cmd);
    rast.finish();
    return target;
}

int maxRed(const Target& t) {
    int m = 0;
    for (int y = 0; y < t.height; ++y)
        for (int x = 0; x < t.width; ++x) m = std::max(m, int(t.at(x, y, 0)));
    return m;
}

} // namespace

TEST_CASE("Lines: horizontal, vertical, 45° and shallow segments of width 1 and 3", "[rasterizer][lines]") {
    const P segs[][2] = {
        {{2.125, 5.25}, {20.125, 5.25}},    // horizontal
        {{20.125, 5.25}, {2.125, 5.25}},    // the same, reversed
        {{9.25, 3.125}, {9.25, 27.375}},    // vertical
        {{3.125, 2.375}, {25.125, 24.375}}, // 45°, down-right (x-major: |Δx| = |Δy|)
        {{25.125, 3.25}, {4.125, 24.25}},   // 45°, down-left
        {{2.125, 5.25}, {26.125, 13.25}},   // shallow, slope 1/3
        {{5.25, 28.125}, {13.25, 2.125}},   // steep, slope −3 (y-major)
    };
    for (int w : {1, 3}) {
        for (const auto& s : segs) {
            INFO("width " << w << " from " << s[0].x << "," << s[0].y << " to " << s[1].x << "," << s[1].y);
            const Target t = renderLines({s[0], s[1]}, Primitive::Lines, static_cast<float>(w));
            const PixelSet want = reference(s[0], s[1], w);
            CHECK(covered(t) == want);
            CHECK(maxRed(t) == 51); // no pixel twice inside one segment
        }
    }
    // Literal counts: the horizontal width-1 line covers columns 2..19 of row 5;
    // width 3 rows 4..6; the vertical one rows 3..26 of column 9.
    CHECK(reference({2.125, 5.25}, {20.125, 5.25}, 1).size() == 18u);
    CHECK(covered(renderLines({{2.125, 5.25}, {20.125, 5.25}}, Primitive::Lines, 1)).count({19, 5}) == 1u);
    CHECK(covered(renderLines({{2.125, 5.25}, {20.125, 5.25}}, Primitive::Lines, 3)).size() == 54u);
    CHECK(covered(renderLines({{9.25, 3.125}, {9.25, 27.375}}, Primitive::Lines, 1)).size() == 24u);
    // Widths round to nearest: 2.6 → 3, 0.2 → 1 (the minimum).
    CHECK(covered(renderLines({{2.125, 5.25}, {20.125, 5.25}}, Primitive::Lines, 2.6f)).size() == 54u);
    CHECK(covered(renderLines({{2.125, 5.25}, {20.125, 5.25}}, Primitive::Lines, 0.2f)).size() == 18u);
}

TEST_CASE("Lines: strip joints of same-direction segments are drawn exactly once", "[rasterizer][lines]") {
    // Both segments x-major, both left to right: their end edges at x = 12.125
    // coincide, so additive blending shows no pixel twice and no gap.
    const std::vector<P> pts = {{2.125, 4.25}, {12.125, 8.375}, {24.125, 6.25}, {30.125, 6.75}};
    for (int w : {1, 3}) {
        const Target t = renderLines(pts, Primitive::LineStrip, static_cast<float>(w));
        PixelSet want;
        for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
            const PixelSet s = reference(pts[i], pts[i + 1], w);
            want.insert(s.begin(), s.end());
        }
        INFO("width " << w);
        CHECK(covered(t) == want);
        CHECK(maxRed(t) == 51);
    }
}

TEST_CASE("Lines: a loop closes, a strip does not", "[rasterizer][lines]") {
    const std::vector<P> pts = {{3.125, 3.25}, {28.125, 6.375}, {14.25, 27.125}};
    PixelSet strip, closing = reference(pts[2], pts[0], 1);
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
        const PixelSet s = reference(pts[i], pts[i + 1], 1);
        strip.insert(s.begin(), s.end());
    }
    PixelSet loop = strip;
    loop.insert(closing.begin(), closing.end());
    REQUIRE(loop.size() > strip.size());
    CHECK(covered(renderLines(pts, Primitive::LineStrip, 1)) == strip);
    CHECK(covered(renderLines(pts, Primitive::LineLoop, 1)) == loop);

    Target target(N, N);
    Rasterizer rast(0);
    rast.beginFrame(target.surfaces(), target.fullViewport());
    const std::vector<float> pos = clipPositions(pts);
    rast.draw(makeDraw(pos, Primitive::LineLoop));
    rast.draw(makeDraw(pos, Primitive::LineStrip));
    rast.draw(makeDraw(pos, Primitive::Lines)); // 3 vertices: one segment, the odd one ignored
    rast.finish();
    CHECK(rast.stats().linesSubmitted == 3u + 2u + 1u);
    CHECK(rast.stats().trianglesSubmitted == 0u);
}

TEST_CASE("Lines: flat shading takes each segment's second vertex", "[rasterizer][lines]") {
    // Loop of three vertices coloured red, green, blue: segment (0,1) is green,
    // (1,2) blue and the closing (2,0) red.
    const std::vector<P> pts = {{3.125, 3.25}, {28.125, 3.25}, {28.125, 28.25}};
    const std::vector<float> colors = {1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1};
    Target target(N, N);
    Rasterizer rast(0);
    rast.beginFrame(target.surfaces(), target.fullViewport());
    rast.clear({});
    const std::vector<float> pos = clipPositions(pts);
    DrawCommand cmd = makeDraw(pos, Primitive::LineLoop);
    cmd.vertices.color = {colors.data(), 4, 0};
    cmd.state.shadeModel = ShadeModel::Flat;
    rast.draw(cmd);
    rast.finish();
    // Row 3 (the top segment), column 28 (the right one), the diagonal at (15, 15).
    CHECK(int(target.at(10, 3, 1)) == 255);
    CHECK(int(target.at(10, 3, 0)) == 0);
    CHECK(int(target.at(28, 15, 2)) == 255);
    CHECK(int(target.at(28, 15, 1)) == 0);
    // The diagonal from (28.125, 28.25) to (3.125, 3.25) covers (15, 15) (centre 15.5, line y 15.625).
    REQUIRE(reference(pts[2], pts[0], 1).count({15, 15}) == 1u);
    CHECK(int(target.at(15, 15, 0)) == 255);
    CHECK(int(target.at(15, 15, 2)) == 0);
}

TEST_CASE("Lines: colours interpolate along the line", "[rasterizer][lines]") {
    const std::vector<P> pts = {{0.125, 10.25}, {32.125, 10.25}};
    const std::vector<float> colors = {0, 0, 0, 1, 1, 0, 0, 1};
    Target target(N, N);
    Rasterizer rast(0);
    rast.beginFrame(target.surfaces(), target.fullViewport());
    rast.clear({});
    const std::vector<float> pos = clipPositions(pts);
    DrawCommand cmd = makeDraw(pos, Primitive::Lines);
    cmd.vertices.color = {colors.data(), 4, 0};
    rast.draw(cmd);
    rast.finish();
    for (int x = 0; x < N; ++x) {
        const double t = (x + 0.5 - 0.125) / 32.0; // §3.4.1's t at the pixel centre
        const int want = static_cast<int>(std::floor(t * 255.0 + 0.5));
        INFO("x " << x);
        CHECK(std::abs(int(target.at(x, 10, 0)) - want) <= 1);
    }
}

TEST_CASE("Lines: a segment crossing the near plane keeps exactly its inside part", "[rasterizer][lines]") {
    // Clip z from −3 to +1 with w = 1: z = −w at the midpoint, window x = 14.125.
    float ax, ay, bx, by;
    windowToClip(2.125, 10.25, N, N, ax, ay);
    windowToClip(26.125, 10.25, N, N, bx, by);
    const std::vector<float> pos = {ax, ay, -3.0f, 1.0f, bx, by, 1.0f, 1.0f};
    for (bool reversed : {false, true}) {
        Target target(N, N);
        Rasterizer rast(0);
        rast.beginFrame(target.surfaces(), target.fullViewport());
        rast.clear({});
        std::vector<float> p = pos;
        if (reversed) p = {pos[4], pos[5], pos[6], pos[7], pos[0], pos[1], pos[2], pos[3]};
        DrawCommand cmd = makeDraw(p, Primitive::Lines);
        rast.draw(cmd);
        rast.finish();
        INFO("reversed " << reversed);
        CHECK(covered(target) == reference({14.125, 10.25}, {26.125, 10.25}, 1)); // columns 14..25
        CHECK(covered(target).size() == 12u);
    }
    // Wholly beyond the near plane: nothing.
    Target target(N, N);
    Rasterizer rast(0);
    rast.beginFrame(target.surfaces(), target.fullViewport());
    rast.clear({});
    const std::vector<float> behind = {ax, ay, -3.0f, 1.0f, bx, by, -1.5f, 1.0f};
    rast.draw(makeDraw(behind, Primitive::Lines));
    rast.finish();
    CHECK(covered(target).empty());
    CHECK(rast.stats().linesSubmitted == 1u);
    CHECK(rast.stats().linesDrawn == 0u);
}
