// Fog: density check (the fog equations live in the rasterizer).
#include <engine/Fog.h>

#include "detail/Check.h"

namespace tessera {

void Fog::setDensity(float d) {
    detail::checkArgument(d >= 0.0f, "Fog::setDensity()", detail::concat("density ", d, " is negative"));
    density_ = d;
    touch();
}

} // namespace tessera
