// The generic fragment program (see FragmentProgram.h): covers every state.
#pragma once

#include "fragment/FragmentProgram.h"

namespace tessera::rast {

void rasterizeGeneric(const SetupTriangle& tri, const DrawState& ds, const PixelRect& r, const Surfaces& target,
                      FragmentCounters& counters);

} // namespace tessera::rast
