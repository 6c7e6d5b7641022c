// Conversions from the engine's GLM types to the rasterizer's plain arrays.
// Used by the frame compiler wherever a value crosses into a rast::DrawCommand.
#pragma once

#include <rasterizer/Uniforms.h>

#include <cstdint>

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

/// A colour channel in [0, 1] as the rasterizer stores it: round(255·c) (§2.13.9).
inline std::uint8_t toUnorm8(float c) noexcept {
    const float s = c > 0.0f ? (c < 1.0f ? c : 1.0f) : 0.0f;
    return static_cast<std::uint8_t>(s * 255.0f + 0.5f);
}

} // namespace tessera::render
