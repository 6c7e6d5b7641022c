// Conversions from the engine's GLM types to the rasterizer's plain arrays.
// Used by the frame compiler wherever a value crosses into a rast::DrawCommand.
#pragma once

#include <rasterizer/Uniforms.h>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

namespace tessera::render {

/// GLM and the rasterizer are both column-major: element [c][r] goes to c·4 + r.
inline rast::Mat4 toRast(const glm::mat4& m) noexcept {
    rast::Mat4 r{};
    for (int c = 0; c < 4; ++c)
        for (int row = 0; row < 4; ++row) r[static_cast<std::size_t>(c * 4 + row)] = m[c][row];
    return r;
}

inline rast::Vec4 toRast(const glm::vec4& v) noexcept { return {v.r, v.g, v.b, v.a}; }

} // namespace tessera::render
