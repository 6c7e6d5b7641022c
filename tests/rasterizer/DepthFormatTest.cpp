// DepthFormatTest: the depth/stencil storage formats of Surface.h (D16, D24S8,
// D32F, D32FS8). Fragment depth is quantized to the format before the compare
// and the write (§2.11.1, §4.1.5: z_b = round(z·(2^n − 1)) for n-bit unsigned),
// clears quantize the same way, the stencil clear writes D24S8's low byte or the
// separate D32FS8 plane, and polygon offset units (§3.5.5) are one stored step
// for the unsigned formats and 2^(e − 23) for float depth.
#include "TestHelpers.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace tessera::rast;
using namespace tessera::rast::test;

namespace {

constexpr int N = 16;
constexpr DepthFormat FORMATS[] = {DepthFormat::D16, DepthFormat::D24S8, DepthFormat::D32F, DepthFormat::D32FS8};

const char* name(DepthFormat f) {
    switch (f) {
    case DepthFormat::D16: return "D16";
    case DepthFormat::D24S8: return "D24S8";
    case DepthFormat::D32F: return "D32F";
    default: return "D32FS8";
    }
}

/// A colour target plus a depth (and stencil) plane of the given format.
struct FormatTarget {
    Target color{N, N, false};
    DepthFormat format;
    std::vector<std::uint16_t> d16;
    std::vector<std::uint32_t> d24;
    std::vector<float> d32;
    std::vector<std::uint8_t> stencil;

    explicit FormatTarget(DepthFormat f) : format(f) {
        const auto n = static_cast<std::size_t>(N * N);
        if (f == DepthFormat::D16) d16.assign(n, 0x1234);
        if (f == DepthFormat::D24S8) d24.assign(n, 0x12345678u);
        if (f == DepthFormat::D32F || f == DepthFormat::D32FS8) d32.assign(n, -7.0f);
        if (f == DepthFormat::D32FS8) stencil.assign(n, 0x33);
    }
    Surfaces surfaces() {
        Surfaces s = color.surfaces();
        s.depth.format = format;
        s.depth.rowStride = N;
        if (!d16.empty()) s.depth.values = d16.data();
        if (!d24.empty()) s.depth.values = d24.data();
        if (!d32.empty()) s.depth.values = d32.data();
        if (!stencil.empty()) s.stencil = {stencil.data(), static_cast<std::size_t>(N)};
        return s;
    }
    /// The stored depth bits of pixel i (D24S8 without its stencil byte).
    double stored(std::size_t i) const {
        switch (format) {
        case DepthFormat::D16: return d16[i];
        case DepthFormat::D24S8: return d24[i] >> 8;
        default: return d32[i];
        }
    }
};

/// The stored value the formula gives for window depth z (z exactly known).
double quantized(DepthFormat f, double z) {
    switch (f) {
    case DepthFormat::D16: return std::floor(z * 65535.0 + 0.5);
    case DepthFormat::D24S8: return std::floor(z * 16777215.0 + 0.5);
    default: return static_cast<float>(z);
    }
}

DrawCommand depthQuad(std::vector<float>& pos, float zNdc, float r, float g, CompareFunc func) {
    pos = rectPositions(0, 0, N, N, N, N, zNdc);
    DrawCommand cmd = makeDraw(pos);
    setColor(cmd, r, g, 0, 1);
    cmd.state.depthTest = true;
    cmd.state.depthWrite = true;
    cmd.state.depthFunc = func;
    return cmd;
}

} // namespace

TEST_CASE("Depth formats: stored values equal the quantization formula", "[rasterizer][depthformat]") {
    // NDC z values whose window depth 0.5·(z + 1) is exact and not a rounding tie.
    const float zs[] = {-0.75f, -0.3125f, 0.125f, 0.6875f, -1.0f, 1.0f};
    for (DepthFormat f : FORMATS) {
        for (float z : zs) {
            FormatTarget t(f);
            Rasterizer rast(0);
            rast.beginFrame(t.surfaces(), t.color.fullViewport());
            ClearParams clear;
            clear.stencil = true;
            clear.stencilValue = 0x5A;
            rast.clear(clear);
            std::vector<float> pos;
            rast.draw(depthQuad(pos, z, 1, 0, CompareFunc::Always));
            rast.finish();
            const double zw = 0.5 * (static_cast<double>(z) + 1.0);
            INFO(name(f) << " z_ndc " << z);
            for (std::size_t i = 0; i < static_cast<std::size_t>(N * N); ++i) {
                REQUIRE(t.stored(i) == quantized(f, zw));
                if (f == DepthFormat::D24S8) REQUIRE((t.d24[i] & 0xFFu) == 0x5Au); // stencil kept
                if (f == DepthFormat::D32FS8) REQUIRE(int(t.stencil[i]) == 0x5A);
            }
        }
    }
    // Literal values: window z 0.125 → D16 8192 (8191.875 rounded), D24 2097152 (2097151.875).
    CHECK(quantized(DepthFormat::D16, 0.125) == 8192.0);
    CHECK(quantized(DepthFormat::D24S8, 0.125) == 2097152.0);
}

TEST_CASE("Depth formats: the depth clear quantizes like a fragment", "[rasterizer][depthformat]") {
    for (DepthFormat f : FORMATS) {
        FormatTarget t(f);
        Rasterizer rast(0);
        rast.beginFrame(t.surfaces(), t.color.fullViewport());
        ClearParams clear;
        clear.depthValue = 0.3f;
        rast.clear(clear);
        rast.finish();
        INFO(name(f));
        for (std::size_t i = 0; i < static_cast<std::size_t>(N * N); ++i)
            REQUIRE(t.stored(i) == quantized(f, static_cast<double>(0.3f)));
        // A fragment at exactly the cleared depth passes LEQUAL, fails LESS.
        rast.beginFrame(t.surfaces(), t.color.fullViewport());
        Viewport vp = t.color.fullViewport();
        vp.depthNear = vp.depthFar = 0.3f; // every fragment at window z = 0.3f
        rast.setViewport(vp);
        std::vector<float> pos;
        DrawCommand less = depthQuad(pos, 0.0f, 1, 0, CompareFunc::Less);
        rast.draw(less);
        rast.finish();
        CHECK(int(t.color.at(3, 3, 0)) == 0);
        DrawCommand lequal = depthQuad(pos, 0.0f, 1, 0, CompareFunc::LEqual);
        rast.draw(lequal);
        rast.finish();
        CHECK(int(t.color.at(3, 3, 0)) == 255);
    }
}

TEST_CASE("Depth formats: LEQUAL coplanar redraw passes and LESS fails in every format", "[rasterizer][depthformat]") {
    for (DepthFormat f : FORMATS) {
        for (CompareFunc func : {CompareFunc::Less, CompareFunc::LEqual}) {
            FormatTarget t(f);
            Rasterizer rast(0);
            rast.beginFrame(t.surfaces(), t.color.fullViewport());
            rast.clear({});
            std::vector<float> pos;
            // A sloped plane: z_ndc from −0.7 to 0.3 across x, so every pixel has its own depth.
            pos = rectPositions(0, 0, N, N, N, N, 0.0f);
            for (std::size_t v = 0; v < pos.size(); v += 4) pos[v + 2] = pos[v] < 0 ? -0.7f : 0.3f;
            DrawCommand first = makeDraw(pos);
            setColor(first, 1, 0, 0, 1);
            first.state.depthTest = first.state.depthWrite = true;
            first.state.depthFunc = CompareFunc::Less;
            rast.draw(first);
            DrawCommand second = first;
            setColor(second, 0, 1, 0, 1);
            second.state.depthFunc = func;
            rast.draw(second);
            rast.finish();
            const bool pass = func == CompareFunc::LEqual;
            INFO(name(f) << (pass ? " LEQUAL" : " LESS"));
            for (int y = 0; y < N; ++y)
                for (int x = 0; x < N; ++x) REQUIRE(int(t.color.at(x, y, 1)) == (pass ? 255 : 0));
            CHECK(rast.stats().fragmentsWritten == (pass ? 2u : 1u) * N * N);
        }
    }
}

TEST_CASE("Depth formats: D16 z-fights where D24S8 and D32F resolve", "[rasterizer][depthformat]") {
    // Two sloped planes, the second nearer by 1e-6 in window z everywhere: less than
    // one D16 step (1/65535 ≈ 1.5e-5) but ~17 D24 steps and ≫ one float ulp.
    auto passes = [](DepthFormat f) {
        FormatTarget t(f);
        Rasterizer rast(0);
        rast.beginFrame(t.surfaces(), t.color.fullViewport());
        rast.clear({});
        std::vector<float> far = rectPositions(0, 0, N, N, N, N, 0.0f);
        std::vector<float> near = far;
        for (std::size_t v = 0; v < far.size(); v += 4) {
            far[v + 2] = far[v] < 0 ? -0.2f : 0.2f;
            near[v + 2] = far[v + 2] - 2e-6f; // window z − 1e-6
        }
        DrawCommand a = makeDraw(far);
        setColor(a, 1, 0, 0, 1);
        a.state.depthTest = a.state.depthWrite = true;
        a.state.depthFunc = CompareFunc::Less;
        rast.draw(a);
        DrawCommand b = makeDraw(near);
        setColor(b, 0, 1, 0, 1);
        b.state.depthTest = b.state.depthWrite = true;
        b.state.depthFunc = CompareFunc::Less;
        rast.draw(b);
        rast.finish();
        int count = 0;
        for (int y = 0; y < N; ++y)
            for (int x = 0; x < N; ++x) count += t.color.at(x, y, 1) == 255;
        return count;
    };
    CHECK(passes(DepthFormat::D32F) == N * N);
    CHECK(passes(DepthFormat::D32FS8) == N * N);
    CHECK(passes(DepthFormat::D24S8) == N * N);
    const int d16 = passes(DepthFormat::D16);
    CHECK(d16 < N * N / 4); // most pixels quantize both planes to the same value
}

TEST_CASE("Depth formats: the stencil clear writes exactly the value and keeps depth", "[rasterizer][depthformat]") {
    for (DepthFormat f : FORMATS) {
        FormatTarget t(f);
        Rasterizer rast(0);
        rast.beginFrame(t.surfaces(), t.color.fullViewport());
        ClearParams depthOnly;
        depthOnly.depthValue = 0.25f;
        rast.clear(depthOnly);
        ClearParams stencilOnly;
        stencilOnly.color = false;
        stencilOnly.depth = false;
        stencilOnly.stencil = true;
        stencilOnly.stencilValue = 0xA7;
        rast.clear(stencilOnly);
        // A scissored stencil clear to 0x11 of the 4×4 block at (2, 3).
        ClearParams part = stencilOnly;
        part.stencilValue = 0x11;
        part.scissorTest = true;
        part.scissor = {2, 3, 4, 4};
        rast.clear(part);
        rast.finish();
        INFO(name(f));
        for (int y = 0; y < N; ++y)
            for (int x = 0; x < N; ++x) {
                const auto i = static_cast<std::size_t>(y * N + x);
                const bool inPart = x >= 2 && x < 6 && y >= 3 && y < 7;
                const int s = inPart ? 0x11 : 0xA7;
                REQUIRE(t.stored(i) == quantized(f, 0.25));
                if (f == DepthFormat::D24S8) {
                    REQUIRE(t.d24[i] == ((4194304u << 8) | static_cast<std::uint32_t>(s))); // 0.25·(2^24−1) → 4194304
                } else if (f == DepthFormat::D32FS8) {
                    REQUIRE(int(t.stencil[i]) == s);
                    REQUIRE(t.d32[i] == 0.25f);
                }
            }
    }
}

TEST_CASE("Depth formats: polygon offset units move depth by exactly r per unit", "[rasterizer][depthformat]") {
    // Flat quad at window z = 0.34375 (NDC −0.3125): the slope term is 0. D16 and
    // D24 move by one stored step per unit (r = 1/(2^n − 1)); float depth by
    // r = 2^(e − 23) with e = −2 (0.34375 ∈ [0.25, 0.5)), i.e. one float ulp per unit.
    const double zw = 0.34375;
    for (DepthFormat f : FORMATS) {
        for (int units : {1, 2, 5, -3}) {
            FormatTarget t(f);
            Rasterizer rast(0);
            rast.beginFrame(t.surfaces(), t.color.fullViewport());
            rast.clear({});
            std::vector<float> pos;
            DrawCommand cmd = depthQuad(pos, -0.3125f, 1, 0, CompareFunc::Always);
            cmd.state.depthOffsetUnits = static_cast<float>(units);
            rast.draw(cmd);
            rast.finish();
            INFO(name(f) << " units " << units);
            const double base = quantized(f, zw);
            double want;
            if (f == DepthFormat::D16) {
                want = base + units;
                CHECK(want == std::floor((zw + units / 65535.0) * 65535.0 + 0.5));
            } else if (f == DepthFormat::D24S8) {
                want = base + units;
            } else {
                want = zw + units * std::ldexp(1.0, -2 - 23);
                float ulps = static_cast<float>(zw);
                for (int k = 0; k < std::abs(units); ++k) ulps = std::nextafter(ulps, units > 0 ? 1.0f : 0.0f);
                CHECK(static_cast<double>(ulps) == want);
            }
            CHECK(t.stored(0) == want);
            CHECK(t.stored(static_cast<std::size_t>(N * N - 1)) == want);
        }
    }
}
