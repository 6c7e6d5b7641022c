// TileRasterizer: renders one tile — runs the tile's bin in command order,
// clearing rectangles and scanning triangles in 2×2 quads over
// bounds ∩ tile with the exact edge functions, then hands covered quads to the
// fragment program the draw's key selected (fragment/FragmentProgram.h). Called by the Rasterizer's finish() through
// TileExecutor, one tile per call, possibly on any worker thread; it writes only
// pixels inside its tile, so tiles never race.
#pragma once

#include "bin/Scene.h"
#include "fragment/FragmentProgram.h"

#include <rasterizer/Surface.h>

namespace tessera::rast {

void renderTile(const Scene& scene, int tile, const Surfaces& target, FragmentCounters& counters) noexcept;

} // namespace tessera::rast
