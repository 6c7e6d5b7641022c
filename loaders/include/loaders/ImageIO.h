// Image files through OpenImageIO: decoding into Image2D (8 bits per channel;
// grey → LUMINANCE, grey+alpha → LUMINANCE_ALPHA, RGB, RGBA, as GLTF-MAPPING.md
// §3.13 says), and writing an Image2D in any format OpenImageIO writes, chosen
// by the file's extension. Errors are ImportError (reading) or tessera::Error
// with code Io (writing), naming the file.
#pragma once

#include <engine/Image2D.h>

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

namespace tessera::loaders {

struct ImageLimits {
    std::int64_t maxPixels = 8192LL * 8192LL; ///< width × height above this is refused
    int maxEdge = 8192;
};

/// Decodes an image file. `jsonPath` is used in error messages ("" for none).
Ref<Image2D> readImage(const std::filesystem::path& file, const ImageLimits& limits = {});
/// Decodes an image held in memory (a glTF bufferView or data URI). `name` names
/// the source in error messages, `jsonPath` its place in the glTF file.
Ref<Image2D> readImage(std::span<const std::uint8_t> bytes, const std::string& name,
                       const std::string& jsonPath, const ImageLimits& limits = {});
/// Writes `image` to `file` (format from the extension: .png, .exr, .tif, .jpg, …).
void writeImage(const Image2D& image, const std::filesystem::path& file);

} // namespace tessera::loaders
