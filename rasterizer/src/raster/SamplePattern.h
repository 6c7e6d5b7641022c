// SamplePattern: where the MAX_SAMPLES samples of a pixel lie (Surface.h gives
// them from the pixel's corner), as offsets from the pixel centre in fixed-point
// units (1/256 pixel, EdgeFunction.h), so edge functions and depth are evaluated
// at a sample exactly: E(sample) = E(centre) + (a/256)·dx + (b/256)·dy, with a
// and b multiples of 256 — integers, the same top-left rule, hence watertight
// per sample as at pixel centres.
#pragma once

#include "setup/EdgeFunction.h"

#include <rasterizer/Surface.h>

#include <cstdint>

namespace tessera::rast {

inline constexpr std::int64_t SAMPLE_DX[MAX_SAMPLES] = {-32, 96, -96, 32};
inline constexpr std::int64_t SAMPLE_DY[MAX_SAMPLES] = {-96, -32, 32, 96};
/// Largest |offset| on either axis: how far beyond the centres a triangle's
/// candidate pixels and tiles must reach.
inline constexpr std::int64_t MAX_SAMPLE_OFFSET = 96;

/// Edge value at sample s of the pixel whose centre value is `centre`.
constexpr std::int64_t atSample(const EdgeFunction& e, std::int64_t centre, int s) noexcept {
    return centre + (e.a / FIXED_ONE) * SAMPLE_DX[s] + (e.b / FIXED_ONE) * SAMPLE_DY[s];
}

/// The first n samples (s0 … s(n−1)): the masks of alpha-to-coverage and sample
/// coverage for a value v are firstSamples(round(4·v)).
constexpr unsigned firstSamples(int n) noexcept { return (1u << n) - 1u; }

} // namespace tessera::rast
