// The fast instances for RGBA8 targets, untextured (see FastSpec.h).
#include "fragment/programs/FastSpec.h"

namespace tessera::rast {

const FastProgram FAST_PROGRAMS_UNTEXTURED[4] = {
    fastProgram<FastSpec<ColorFormat::RGBA8, false, true, true, false>>("rgba8-untextured-depth-opaque"),
    fastProgram<FastSpec<ColorFormat::RGBA8, false, true, false, false>>("rgba8-untextured-depthtest-opaque"),
    fastProgram<FastSpec<ColorFormat::RGBA8, false, true, true, true>>("rgba8-untextured-depth-blend"),
    fastProgram<FastSpec<ColorFormat::RGBA8, false, true, false, true>>("rgba8-untextured-depthtest-blend"),
};

} // namespace tessera::rast
