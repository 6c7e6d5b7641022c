// The fast instances for RGBA8 targets, textured (see FastSpec.h).
#include "fragment/programs/FastSpec.h"

namespace tessera::rast {

const FastProgram FAST_PROGRAMS_TEXTURED[4] = {
    fastProgram<FastSpec<ColorFormat::RGBA8, true, true, true, false>>("rgba8-textured-depth-opaque"),
    fastProgram<FastSpec<ColorFormat::RGBA8, true, true, false, false>>("rgba8-textured-depthtest-opaque"),
    fastProgram<FastSpec<ColorFormat::RGBA8, true, true, true, true>>("rgba8-textured-depth-blend"),
    fastProgram<FastSpec<ColorFormat::RGBA8, true, true, false, true>>("rgba8-textured-depthtest-blend"),
};

} // namespace tessera::rast
