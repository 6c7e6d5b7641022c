// convertImage: see ImageFormat.h.
#include "ImageFormat.h"

#include <array>
#include <cstdint>

namespace tessera::loaders::gltf {

namespace {

bool hasAlpha(Image2D::Format f) {
    return f == Image2D::ALPHA || f == Image2D::LUMINANCE_ALPHA || f == Image2D::RGBA;
}

/// Pixel `i` of `image` as R, G, B, A (GL's expansion of each base format).
std::array<std::uint8_t, 4> rgba(const Image2D& image, std::size_t i) {
    const std::uint8_t* p = image.pixels().data() + i * std::size_t(Image2D::bytesPerPixel(image.getFormat()));
    switch (image.getFormat()) {
    case Image2D::ALPHA: return {0, 0, 0, p[0]};
    case Image2D::LUMINANCE: return {p[0], p[0], p[0], 255};
    case Image2D::LUMINANCE_ALPHA: return {p[0], p[0], p[0], p[1]};
    case Image2D::RGB: return {p[0], p[1], p[2], 255};
    case Image2D::RGBA: return {p[0], p[1], p[2], p[3]};
    }
    return {0, 0, 0, 255};
}

} // namespace

Ref<Image2D> convertImage(const Ref<Image2D>& image, Image2D::Format format) {
    if (!image || image->getFormat() == format) return image;
    const std::size_t n = std::size_t(image->getWidth()) * std::size_t(image->getHeight());
    const std::size_t bpp = std::size_t(Image2D::bytesPerPixel(format));
    const bool alphaFromGrey = format == Image2D::ALPHA && !hasAlpha(image->getFormat());
    std::vector<std::uint8_t> out(n * bpp);
    for (std::size_t i = 0; i < n; ++i) {
        const auto c = rgba(*image, i);
        std::uint8_t* q = out.data() + i * bpp;
        switch (format) {
        case Image2D::ALPHA: q[0] = alphaFromGrey ? c[0] : c[3]; break;
        case Image2D::LUMINANCE: q[0] = c[0]; break;
        case Image2D::LUMINANCE_ALPHA: q[0] = c[0]; q[1] = c[3]; break;
        case Image2D::RGB: q[0] = c[0]; q[1] = c[1]; q[2] = c[2]; break;
        case Image2D::RGBA: q[0] = c[0]; q[1] = c[1]; q[2] = c[2]; q[3] = c[3]; break;
        }
    }
    auto converted = std::make_shared<Image2D>(format, image->getWidth(), image->getHeight(), std::move(out));
    converted->setName(image->getName());
    return converted;
}

} // namespace tessera::loaders::gltf
