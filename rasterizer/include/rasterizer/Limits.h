// Limits of the rasterizer: compile-time constants every layer may rely on.
// IMPORTANT: SUBPIXEL_BITS and MAX_TARGET_SIZE together fix the fixed-point
// range of setup (see src/setup/EdgeFunction.h); change them together.
#pragma once

namespace tessera::rast {

inline constexpr int TILE_SIZE = 64;          ///< tiles are TILE_SIZE × TILE_SIZE pixels
inline constexpr int SUBPIXEL_BITS = 8;       ///< vertex snapping: 1/256 pixel
inline constexpr int MAX_TARGET_SIZE = 8192;  ///< largest width or height of a target
inline constexpr int MAX_TEXTURE_UNITS = 4;   ///< GLES 1.1 requires 2; M3G allows more
inline constexpr int MAX_LIGHTS = 8;          ///< GLES 1.1 GL_MAX_LIGHTS
inline constexpr int MAX_TEXTURE_SIZE = 8192; ///< largest texture edge accepted
inline constexpr int MAX_CLIP_PLANES = 6;     ///< GLES 1.1 GL_MAX_CLIP_PLANES (≥ 1 required)
/// Largest rasterized point size and line width in pixels (GL_ALIASED_POINT_SIZE_RANGE,
/// GL_ALIASED_LINE_WIDTH_RANGE upper bounds); larger values are clamped.
inline constexpr int MAX_POINT_SIZE = 64;
inline constexpr int MAX_LINE_WIDTH = 64;

} // namespace tessera::rast
