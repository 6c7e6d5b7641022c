// GenericPipeline: the reference fragment path. It branches at run time on the
// draw's PipelineState and so covers every state combination; specialised
// programs built from a compact key (STYLE.md §5) will be checked against it.
// Called by TileRasterizer for every 2×2 quad with at least one covered pixel,
// on a worker thread, for pixels of that worker's tile only.
//
// Stages, in GLES 1.1 order (§3.7–§4.1): interpolation (perspective-correct
// varyings, screen-linear depth) → texture environment per unit (TexEnv.h) →
// fog (Fog.h) → [scissor: already in the coverage mask] → alpha test →
// depth test and write → blending (Blend.h) → colour write mask → store.
#pragma once

#include "setup/TriangleSetup.h"

#include <rasterizer/Surface.h>

#include <cstdint>

namespace tessera::rast {

/// Per-thread fragment counters, merged by the Rasterizer in finish(). Padded
/// to a cache line so workers never share one.
struct alignas(64) FragmentCounters {
    std::uint64_t shaded = 0;  ///< covered pixels entering the fragment stage
    std::uint64_t written = 0; ///< fragments that passed every test
};

/// Shades quad (x, y)…(x+1, y+1). `e[p][i]` is the unbiased value of edge i at
/// pixel p (0 top-left, 1 top-right, 2 bottom-left, 3 bottom-right); bit p of
/// `mask` says pixel p is covered (and inside target and scissor).
/// `state` is the draw state the tile's last SetState command carried (the
/// same object as tri.draw; the tile reads it from its bin, not per triangle).
void shadeQuadGeneric(const SetupTriangle& tri, const DrawState& state, const Surfaces& target, int x, int y,
                      const std::int64_t e[4][3], unsigned mask, FragmentCounters& counters) noexcept;

} // namespace tessera::rast
