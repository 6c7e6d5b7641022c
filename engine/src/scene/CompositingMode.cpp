// CompositingMode: range checks and the alpha threshold's M3G meaning (the preset →
// GLES mapping is the frame compiler's).
#include <engine/CompositingMode.h>

#include "detail/Check.h"
#include "scene/Duplicate.h"

namespace tessera {

void CompositingMode::setAlphaThreshold(float t) {
    detail::checkRange(t, 0.0f, 1.0f, "CompositingMode::setAlphaThreshold()", "threshold");
    // M3G: threshold 0 passes everything, so it is no test at all (and keeps the
    // fragment program free of one).
    alphaFunc_ = t > 0.0f ? GEQUAL : ALWAYS;
    alphaRef_ = t;
    touch();
}

void CompositingMode::setAlphaTest(CompareFunc func, float ref) {
    detail::checkArgument(func >= NEVER && func <= ALWAYS, "CompositingMode::setAlphaTest()",
                          detail::concat("compare function ", int(func), " is not one of NEVER … ALWAYS"));
    detail::checkRange(ref, 0.0f, 1.0f, "CompositingMode::setAlphaTest()", "ref");
    alphaFunc_ = func;
    alphaRef_ = ref;
    touch();
}

void CompositingMode::setLogicOp(LogicOp op) {
    detail::checkArgument(op >= LOGIC_NONE && op <= LOGIC_SET, "CompositingMode::setLogicOp()",
                          detail::concat("logic op ", int(op), " is not LOGIC_NONE or one of the 16 operations"));
    logicOp_ = op;
    touch();
}

void CompositingMode::setScissor(bool enabled, int x, int y, int width, int height) {
    detail::checkArgument(width >= 0 && height >= 0, "CompositingMode::setScissor()",
                          detail::concat("scissor size ", width, "x", height, " must not be negative"));
    scissorEnabled_ = enabled;
    scissor_ = {x, y, width, height};
    touch();
}

std::vector<Object3D*> CompositingMode::getReferences() const {
    std::vector<Object3D*> refs;
    if (blender_) refs.push_back(blender_.get());
    if (stencil_) refs.push_back(stencil_.get());
    return refs;
}

Ref<Object3D> CompositingMode::duplicate() const { return detail::makeDuplicate(*this); }

} // namespace tessera
