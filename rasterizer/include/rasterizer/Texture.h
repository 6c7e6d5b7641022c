// Texture images as the rasterizer samples them: an immutable RGBA8 mip chain
// plus the base format the texture environment sees (GLES 1.1 §3.7.12, table 3.15).
// Created once, shared by any number of draws; it must outlive every frame that
// samples it.
#pragma once

#include <rasterizer/Limits.h>

#include <cstdint>
#include <memory>
#include <vector>

namespace tessera::rast {

/// Base internal format: which of R, G, B, A the environment treats as present.
enum class TextureFormat : std::uint8_t { Alpha, Luminance, LuminanceAlpha, RGB, RGBA };

struct MipLevel {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> texels; ///< RGBA8, row 0 first (texture t = 0)
};

class Texture {
public:
    /// Builds a texture from RGBA8 texels (width × height × 4 bytes, row 0 = t 0).
    /// Luminance is stored replicated in R, G and B. When `generateMipmaps` is set the
    /// chain is completed down to 1 × 1 with the box filter of GLTF-MAPPING.md
    /// ("generated mipmaps": (sum of 2×2, clamped, + 2) / 4 per channel, integers).
    /// Expects 1 ≤ width, height ≤ MAX_TEXTURE_SIZE and texels.size() == width*height*4.
    static std::shared_ptr<const Texture> create(int width, int height, TextureFormat format,
                                                 std::vector<std::uint8_t> texels,
                                                 bool generateMipmaps);

    TextureFormat format() const noexcept { return format_; }
    int levelCount() const noexcept { return static_cast<int>(levels_.size()); }
    const MipLevel& level(int i) const noexcept { return levels_[static_cast<std::size_t>(i)]; }

private:
    Texture() = default;
    TextureFormat format_ = TextureFormat::RGBA;
    std::vector<MipLevel> levels_;
};

} // namespace tessera::rast
