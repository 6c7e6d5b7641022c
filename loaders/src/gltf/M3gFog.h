// A TESSERA_m3g `fog` object (material or scene, GLTF-MAPPING.md §2, §3.16) as an
// engine Fog. Absent fields keep M3G's Fog defaults (LINEAR, black, density 1,
// near 0, far 1), the only defaults there are: glTF itself has no fog.
#pragma once

#include "M3gExtension.h"

#include <engine/Fog.h>

namespace tessera::loaders::gltf::m3g {

inline Ref<Fog> makeFog(const FogSpec& spec) {
    auto fog = std::make_shared<Fog>();
    if (spec.mode) fog->setMode(*spec.mode);
    if (spec.color) fog->setColor(*spec.color);
    if (spec.density) fog->setDensity(*spec.density);
    fog->setLinear(spec.near.value_or(fog->getNearDistance()), spec.far.value_or(fog->getFarDistance()));
    return fog;
}

} // namespace tessera::loaders::gltf::m3g
