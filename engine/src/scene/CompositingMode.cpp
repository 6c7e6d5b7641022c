// CompositingMode: range checks (the preset → GLES mapping is the frame compiler's).
#include <engine/CompositingMode.h>

#include "detail/Check.h"

namespace tessera {

void CompositingMode::setAlphaThreshold(float t) {
    detail::checkRange(t, 0.0f, 1.0f, "CompositingMode::setAlphaThreshold()", "threshold");
    alphaThreshold_ = t;
    touch();
}

} // namespace tessera
