// The Mesa backend's own checks: every format it compares is stored by Mesa with
// exactly our bits, and a target uploaded and read back with no operation in
// between comes back bit for bit (so the differential tests compare rendering,
// not the transfer).
#include "mesa/MesaFixture.h"

#include <catch2/catch.hpp>

#include <cstdint>
#include <random>

using namespace tessera;
using namespace tessera::test::mesa;

TEST_CASE("Mesa: formats stored with exactly our bits", "[mesa]") {
    MesaReference& mesa = sharedMesa();
    for (ColorFormat f : ALL_COLOR_FORMATS) {
        const FormatCheck c = mesa.checkColorFormat(f);
        if (!c.exact) WARN("mesa[" << mesa.driver() << "] " << c.description);
    }
    for (rast::DepthFormat f : ALL_DEPTH_FORMATS) {
        const FormatCheck c = mesa.checkDepthFormat(f);
        INFO(c.description);
        CHECK(c.exact); // the four depth formats are core GL 3.0: Mesa must have them
    }
}

TEST_CASE("Mesa: upload and read-back are exact in every format", "[mesa]") {
    MesaReference& mesa = sharedMesa();
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> byte(0, 255);
    for (ColorFormat cf : ALL_COLOR_FORMATS) {
        if (!mesa.checkColorFormat(cf).exact) continue; // reported by the test above
        for (int d = -1; d < 4; ++d) {
            const std::optional<rast::DepthFormat> df =
                d < 0 ? std::nullopt : std::optional<rast::DepthFormat>(ALL_DEPTH_FORMATS[d]);
            INFO(name(cf) << " + " << (df ? name(*df) : "no depth"));
            // Odd sizes, so that row order and padding are visible.
            TargetImage t(13, 7, cf, df);
            for (auto& b : t.color) b = static_cast<std::uint8_t>(byte(rng));
            for (auto& v : t.depth16) v = static_cast<std::uint16_t>(byte(rng) << 8 | byte(rng));
            for (auto& v : t.depth24s8) v = static_cast<std::uint32_t>(byte(rng)) << 24 | static_cast<std::uint32_t>(byte(rng)) << 16 |
                                            static_cast<std::uint32_t>(byte(rng)) << 8 | static_cast<std::uint32_t>(byte(rng));
            for (auto& v : t.depth32f) v = static_cast<float>(byte(rng) * 256 + byte(rng)) / 65536.0f;
            for (auto& v : t.stencil8) v = static_cast<std::uint8_t>(byte(rng));
            TargetImage back = t;
            mesa.render(back, {});
            CHECK(back.color == t.color);
            CHECK(back.depth16 == t.depth16);
            CHECK(back.depth24s8 == t.depth24s8);
            CHECK(back.depth32f == t.depth32f);
            CHECK(back.stencil8 == t.stencil8);
        }
    }
}
