// Colour conversion between the float fragment colour and 8-bit unorm storage
// (GLES 1.1 §2.13.9: c·(2^8 − 1), rounded to nearest, after clamping to [0, 1]).
// Used by every fragment stage that reads or writes the RGBA8 surface.
#pragma once

#include <cstdint>

namespace tessera::rast {

/// Clamps to [0, 1]; NaN becomes 0 so a bad input can never reach a store.
inline float saturate(float v) noexcept { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; }

inline std::uint8_t toUnorm8(float v) noexcept {
    return static_cast<std::uint8_t>(saturate(v) * 255.0f + 0.5f);
}

inline float fromUnorm8(std::uint8_t v) noexcept { return static_cast<float>(v) * (1.0f / 255.0f); }

} // namespace tessera::rast
