// What the Mesa tests share: the one MesaReference of the process (OSMesa picks
// its driver, from GALLIUM_DRIVER, once per process) and the format lists.
#pragma once

#include "mesa/MesaReference.h"

#include <array>

namespace tessera::test::mesa {

/// The process's Mesa context, made on first use.
inline MesaReference& sharedMesa() {
    static MesaReference mesa;
    return mesa;
}

inline constexpr std::array<ColorFormat, 7> ALL_COLOR_FORMATS = {
    ColorFormat::RGBA8,    ColorFormat::RGB8, ColorFormat::RGB565, ColorFormat::RGBA4444,
    ColorFormat::RGBA5551, ColorFormat::L8,   ColorFormat::A8};
inline constexpr std::array<rast::DepthFormat, 4> ALL_DEPTH_FORMATS = {
    rast::DepthFormat::D16, rast::DepthFormat::D24S8, rast::DepthFormat::D32F, rast::DepthFormat::D32FS8};

} // namespace tessera::test::mesa
