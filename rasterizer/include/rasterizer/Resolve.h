// Resolving a multisampled colour plane (Surfaces::samples = 4) to one sample
// per pixel: each channel of each pixel is the average of its four samples,
// (sum + 2) / 4 in the format's integer values — the box filter GL leaves to
// the implementation (§3.2 "combined to produce a single colour").
#pragma once

#include <rasterizer/Surface.h>

namespace tessera::rast {

/// Writes the resolved colour of `multisampled` (its width × height pixels of
/// `samples` samples each, as Surface.h lays them out) into `out`, which has the
/// same format and one sample per pixel. samples = 1 copies. Call after finish().
void resolveSamples(const Surfaces& multisampled, const ColorSurface& out);

} // namespace tessera::rast
