// Texture2D: image, filters, wraps and environment function of a texture unit.
#include <engine/Texture2D.h>

#include "detail/Check.h"

namespace tessera {

Texture2D::Texture2D(Ref<Image2D> image) { setImage(std::move(image)); }

void Texture2D::setImage(Ref<Image2D> image) {
    detail::checkNotNull(image.get(), "Texture2D::setImage()", "image");
    image_ = std::move(image);
    touch();
}

void Texture2D::setFiltering(Filter levelFilter, Filter imageFilter) {
    const char* call = "Texture2D::setFiltering()";
    detail::checkArgument(imageFilter == FILTER_LINEAR || imageFilter == FILTER_NEAREST, call,
                          "image filter must be FILTER_LINEAR or FILTER_NEAREST");
    const bool linear = imageFilter == FILTER_LINEAR;
    switch (levelFilter) {
    case FILTER_BASE_LEVEL: minFilter_ = linear ? FILTER_LINEAR : FILTER_NEAREST; break;
    case FILTER_NEAREST: minFilter_ = linear ? FILTER_LINEAR_MIPMAP_NEAREST : FILTER_NEAREST_MIPMAP_NEAREST; break;
    case FILTER_LINEAR: minFilter_ = linear ? FILTER_LINEAR_MIPMAP_LINEAR : FILTER_NEAREST_MIPMAP_LINEAR; break;
    default: detail::checkArgument(false, call, "level filter must be FILTER_BASE_LEVEL, FILTER_LINEAR or FILTER_NEAREST");
    }
    magFilter_ = imageFilter;
    touch();
}

void Texture2D::setMinMagFilter(Filter minFilter, Filter magFilter) {
    const char* call = "Texture2D::setMinMagFilter()";
    detail::checkArgument(minFilter != FILTER_BASE_LEVEL, call, "FILTER_BASE_LEVEL is a level filter, not a GL filter");
    detail::checkArgument(magFilter == FILTER_LINEAR || magFilter == FILTER_NEAREST, call,
                          "magnification filter must be FILTER_LINEAR or FILTER_NEAREST");
    minFilter_ = minFilter;
    magFilter_ = magFilter;
    touch();
}

void Texture2D::setWrapping(Wrap s, Wrap t) {
    auto ok = [](Wrap w) { return w == WRAP_CLAMP || w == WRAP_REPEAT || w == WRAP_MIRROR; };
    detail::checkArgument(ok(s) && ok(t), "Texture2D::setWrapping()", "unknown wrap mode");
    wrapS_ = s;
    wrapT_ = t;
    touch();
}

std::vector<Object3D*> Texture2D::getReferences() const { return {image_.get()}; }

} // namespace tessera
