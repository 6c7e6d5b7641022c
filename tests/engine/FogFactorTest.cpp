// FogFactorTest: the engine's Fog::factor() is the rasterizer's fog function
// (rast::fogFactor, <rasterizer/FogFunction.h>) and the formulas of GLES 1.1
// §3.8, at the 101 integer distances 0…100 of the plot of the chapter's
// Figure 3.20 (tools/plot-fog): LINEAR from 20 to 70, EXPONENTIAL and
// EXPONENTIAL_SQUARED with density 1/50.
#include <engine/Fog.h>

#include <rasterizer/FogFunction.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <memory>

using namespace tessera;

TEST_CASE("Fog::factor is rast::fogFactor and the formulas at the plot's distances", "[engine][fog-range]") {
    auto linear = std::make_shared<Fog>();
    linear->setMode(Fog::LINEAR);
    linear->setLinear(20.0f, 70.0f);
    auto exp = std::make_shared<Fog>();
    exp->setMode(Fog::EXPONENTIAL);
    exp->setDensity(1.0f / 50.0f);
    auto exp2 = std::make_shared<Fog>();
    exp2->setMode(Fog::EXPONENTIAL_SQUARED);
    exp2->setDensity(1.0f / 50.0f);

    // Tolerance against the double formulas: 4·2^−24 absolute, the float
    // function's rounding (see tests/rasterizer/FogRangeTest.cpp; here x = d·z ≤ 2
    // and (d·z)² ≤ 4, so the relative bound (4 + 3x)·2^−24 is within 16 ulps).
    const double ulp = 1.0 / 16777216.0;
    int mismatches = 0;
    for (int i = 0; i <= 100; ++i) {
        const float z = float(i);
        const double d = double(1.0f / 50.0f);
        const float fl = linear->factor(z), fe = exp->factor(z), fe2 = exp2->factor(z);
        const double wl = std::clamp((70.0 - i) / 50.0, 0.0, 1.0);
        const double we = std::exp(-d * i), we2 = std::exp(-(d * i) * (d * i));
        INFO("z = " << i << ": linear " << fl << " / " << wl << ", exp " << fe << " / " << we << ", exp2 " << fe2
                    << " / " << we2);
        // Bit for bit the rasterizer's function (what fragments get).
        const bool same = fl == rast::fogFactor(rast::FogMode::Linear, z, 20.0f, 70.0f, 1.0f) &&
                          fe == rast::fogFactor(rast::FogMode::Exp, z, 0.0f, 1.0f, 1.0f / 50.0f) &&
                          fe2 == rast::fogFactor(rast::FogMode::Exp2, z, 0.0f, 1.0f, 1.0f / 50.0f);
        CHECK(same);
        // And the formulas.
        const bool close = std::fabs(fl - wl) <= 4 * ulp && std::fabs(fl - wl) <= wl * 4 * ulp &&
                           std::fabs(fe - we) <= we * (4 + 3 * d * i) * ulp &&
                           std::fabs(fe2 - we2) <= we2 * (4 + 3 * (d * i) * (d * i)) * ulp;
        CHECK(close);
        if (i <= 20) CHECK(fl == 1.0f); // exactly no fog up to start
        if (i >= 70) CHECK(fl == 0.0f); // exactly full fog from end
        mismatches += !(same && close);
    }
    CHECK(mismatches == 0);
    // The values the plot shows (docs/images/fog-figure-3-20.*).
    CHECK(linear->factor(50.0f) == Approx(0.4).margin(1e-6));
    CHECK(exp->factor(100.0f) == Approx(std::exp(-2.0)).margin(1e-6));   // 0.135
    CHECK(exp2->factor(100.0f) == Approx(std::exp(-4.0)).margin(1e-6));  // 0.018
    CHECK(exp->factor(0.0f) == 1.0f);
    CHECK(exp2->factor(0.0f) == 1.0f);
}
