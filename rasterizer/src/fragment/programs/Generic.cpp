// The generic instance: every answer from the key at run time (GenericSpec),
// so it covers every state; the reference the fast instances are tested against.
#include "fragment/programs/Generic.h"

namespace tessera::rast {

void rasterizeGeneric(const SetupTriangle& tri, const DrawState& ds, const PixelRect& r, const Surfaces& target,
                      FragmentCounters& counters) {
    rasterizeWith<GenericSpec>(tri, ds, r, target, counters);
}

} // namespace tessera::rast
