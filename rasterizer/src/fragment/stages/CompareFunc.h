// The eight comparison functions shared by the alpha test (§4.1.4) and the depth
// test (§4.1.5): the fragment value is the left operand, the stored or
// reference value the right one ("passes if the incoming value is less than…").
#pragma once

#include <rasterizer/PipelineState.h>

namespace tessera::rast {

template <class T>
inline bool compare(CompareFunc f, T incoming, T reference) noexcept {
    switch (f) {
    case CompareFunc::Never: return false;
    case CompareFunc::Less: return incoming < reference;
    case CompareFunc::Equal: return incoming == reference;
    case CompareFunc::LEqual: return incoming <= reference;
    case CompareFunc::Greater: return incoming > reference;
    case CompareFunc::NotEqual: return incoming != reference;
    case CompareFunc::GEqual: return incoming >= reference;
    case CompareFunc::Always:
    default: return true;
    }
}

} // namespace tessera::rast
