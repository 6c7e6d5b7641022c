// Texture: filters, wraps, function, combiner and coordinates of a texture unit.
#include <engine/Texture.h>

#include <engine/Camera.h>
#include <engine/Light.h>

#include "detail/Check.h"

namespace tessera {

void Texture::setFiltering(Filter levelFilter, Filter imageFilter) {
    const char* call = "Texture::setFiltering()";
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

void Texture::setMinMagFilter(Filter minFilter, Filter magFilter) {
    const char* call = "Texture::setMinMagFilter()";
    detail::checkArgument(minFilter >= FILTER_LINEAR && minFilter <= FILTER_LINEAR_MIPMAP_LINEAR, call,
                          detail::concat("minification filter ", int(minFilter), " is not a GL filter"));
    detail::checkArgument(magFilter == FILTER_LINEAR || magFilter == FILTER_NEAREST, call,
                          "magnification filter must be FILTER_LINEAR or FILTER_NEAREST");
    minFilter_ = minFilter;
    magFilter_ = magFilter;
    touch();
}

void Texture::setWrapping(Wrap s, Wrap t) {
    auto ok = [](Wrap w) { return w == WRAP_CLAMP || w == WRAP_REPEAT || w == WRAP_MIRROR; };
    detail::checkArgument(ok(s) && ok(t), "Texture::setWrapping()",
                          detail::concat("wrap modes (", int(s), ", ", int(t), ") must be WRAP_CLAMP, WRAP_REPEAT or WRAP_MIRROR"));
    wrapS_ = s;
    wrapT_ = t;
    touch();
}

void Texture::setBlending(Function f) {
    detail::checkArgument(f >= FUNC_ADD && f <= FUNC_REPLACE, "Texture::setBlending()",
                          detail::concat("function ", int(f), " is not a texture function"));
    function_ = f;
    touch();
}

void Texture::setCoordinateGeneration(Coordinates mode) {
    detail::checkArgument(mode >= TEXCOORD && mode <= NORMAL_MAP, "Texture::setCoordinateGeneration()",
                          detail::concat("coordinates ", int(mode), " is not a coordinate source"));
    coordinates_ = mode;
    touch();
}

std::vector<Object3D*> Texture::getReferences() const {
    std::vector<Object3D*> refs = Transformable::getReferences();
    if (combiner_) refs.push_back(combiner_.get());
    if (projector_) refs.push_back(projector_);
    if (bumpLight_) refs.push_back(bumpLight_);
    return refs;
}

} // namespace tessera
