// TextureCube: the six faces of a cube-map texture unit.
#include <engine/TextureCube.h>

#include "detail/Check.h"
#include "scene/Duplicate.h"

#include <rasterizer/Limits.h>

#include <cmath>

namespace tessera {

TextureCube::TextureCube(std::array<Ref<Image2D>, 6> faces) { setFaces(std::move(faces)); }

void TextureCube::setFaces(std::array<Ref<Image2D>, 6> faces) {
    const char* call = "TextureCube::setFaces()";
    for (std::size_t i = 0; i < 6; ++i) {
        detail::checkNotNull(faces[i].get(), call, "a face");
        const Image2D& f = *faces[i];
        detail::checkArgument(f.getWidth() == f.getHeight(), call,
                              detail::concat("face ", i, " is ", f.getWidth(), "x", f.getHeight(), ", not square"));
        detail::checkArgument(f.getWidth() == faces[0]->getWidth() && f.getFormat() == faces[0]->getFormat(), call,
                              detail::concat("face ", i, " differs from face 0 in size or format"));
    }
    faces_ = std::move(faces);
    touch();
}

const Ref<Image2D>& TextureCube::getFace(Face face) const {
    detail::checkIndex(face, 6, "TextureCube::getFace()", "face");
    return faces_[static_cast<std::size_t>(face)];
}

std::vector<Object3D*> TextureCube::getReferences() const {
    std::vector<Object3D*> refs = Texture::getReferences();
    for (const auto& f : faces_) refs.push_back(f.get());
    if (viewpoint_) refs.push_back(viewpoint_);
    return refs;
}

namespace {
std::array<Ref<Image2D>, 6> blackFaces(int size) {
    std::array<Ref<Image2D>, 6> faces;
    for (auto& f : faces) f = std::make_shared<Image2D>(Image2D::RGB, size, size);
    return faces;
}
} // namespace

void TextureCube::setRenderSource(Node* viewpoint, int size, float near, float far) {
    const char* call = "TextureCube::setRenderSource()";
    detail::checkNotNull(viewpoint, call, "viewpoint");
    detail::checkArgument(size >= 1 && size <= rast::MAX_TEXTURE_SIZE, call,
                          detail::concat("size ", size, " is not in [1, ", rast::MAX_TEXTURE_SIZE, "]"));
    detail::checkArgument(near > 0.0f && far > near && std::isfinite(far), call,
                          detail::concat("near ", near, " and far ", far, " must satisfy 0 < near < far < inf"));
    viewpoint_ = viewpoint;
    near_ = near;
    far_ = far;
    faces_ = blackFaces(size);
    touch();
}

Ref<Object3D> TextureCube::duplicate() const {
    Ref<Object3D> copy = detail::makeDuplicate(*this);
    if (viewpoint_) static_cast<TextureCube&>(*copy).faces_ = blackFaces(getSize());
    return copy;
}

} // namespace tessera
