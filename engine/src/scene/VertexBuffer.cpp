// VertexBuffer: a Mesh's vertex arrays, with M3G's scale and bias.
#include <engine/VertexBuffer.h>

#include "detail/Check.h"
#include "scene/Duplicate.h"

namespace tessera {

void VertexBuffer::checkCount(const VertexArray& a, const char* call) const {
    const int n = getVertexCount();
    detail::checkArgument(n == 0 || a.getVertexCount() == n, call,
                          detail::concat("array has ", a.getVertexCount(), " vertices, the buffer has ", n));
}

int VertexBuffer::getVertexCount() const noexcept {
    for (const VertexArray* a : {positions_.get(), normals_.get(), colors_.get(), tangents_.get()})
        if (a) return a->getVertexCount();
    for (const auto& t : texCoords_)
        if (t) return t->getVertexCount();
    return 0;
}

void VertexBuffer::setPositions(Ref<VertexArray> positions, float scale, const glm::vec3& bias) {
    const char* call = "VertexBuffer::setPositions()";
    if (positions) {
        detail::checkArgument(positions->getComponentCount() >= 2, call, "positions need 2 to 4 components");
        if (positions_ != positions) checkCount(*positions, call);
    }
    positions_ = std::move(positions);
    positionScale_ = scale;
    positionBias_ = bias;
    touch();
}

void VertexBuffer::setNormals(Ref<VertexArray> normals) {
    const char* call = "VertexBuffer::setNormals()";
    if (normals) {
        detail::checkArgument(normals->getComponentCount() == 3, call, "normals need 3 components");
        if (normals_ != normals) checkCount(*normals, call);
    }
    normals_ = std::move(normals);
    touch();
}

void VertexBuffer::setColors(Ref<VertexArray> colors) {
    const char* call = "VertexBuffer::setColors()";
    if (colors) {
        detail::checkArgument(colors->getComponentCount() >= 3, call, "colours need 3 or 4 components");
        if (colors_ != colors) checkCount(*colors, call);
    }
    colors_ = std::move(colors);
    touch();
}

void VertexBuffer::setTangents(Ref<VertexArray> tangents) {
    const char* call = "VertexBuffer::setTangents()";
    if (tangents) {
        detail::checkArgument(tangents->getComponentCount() == 4, call,
                              detail::concat("tangents need 4 components, not ", tangents->getComponentCount()));
        if (tangents_ != tangents) checkCount(*tangents, call);
    }
    tangents_ = std::move(tangents);
    touch();
}

void VertexBuffer::setTexCoords(int unit, Ref<VertexArray> texCoords, float scale, const glm::vec3& bias) {
    const char* call = "VertexBuffer::setTexCoords()";
    detail::checkIndex(unit, MAX_TEXTURE_UNITS, call, "unit");
    if (texCoords && texCoords_[static_cast<std::size_t>(unit)] != texCoords) checkCount(*texCoords, call);
    texCoords_[static_cast<std::size_t>(unit)] = std::move(texCoords);
    texScale_[static_cast<std::size_t>(unit)] = scale;
    texBias_[static_cast<std::size_t>(unit)] = bias;
    touch();
}

const Ref<VertexArray>& VertexBuffer::getTexCoords(int unit) const {
    detail::checkIndex(unit, MAX_TEXTURE_UNITS, "VertexBuffer::getTexCoords()", "unit");
    return texCoords_[static_cast<std::size_t>(unit)];
}
float VertexBuffer::getTexCoordScale(int unit) const {
    detail::checkIndex(unit, MAX_TEXTURE_UNITS, "VertexBuffer::getTexCoordScale()", "unit");
    return texScale_[static_cast<std::size_t>(unit)];
}
const glm::vec3& VertexBuffer::getTexCoordBias(int unit) const {
    detail::checkIndex(unit, MAX_TEXTURE_UNITS, "VertexBuffer::getTexCoordBias()", "unit");
    return texBias_[static_cast<std::size_t>(unit)];
}

std::vector<Object3D*> VertexBuffer::getReferences() const {
    std::vector<Object3D*> r;
    for (const VertexArray* a : {positions_.get(), normals_.get(), colors_.get(), tangents_.get()})
        if (a) r.push_back(const_cast<VertexArray*>(a));
    for (const auto& t : texCoords_)
        if (t) r.push_back(t.get());
    return r;
}

Ref<Object3D> VertexBuffer::duplicate() const { return detail::makeDuplicate(*this); }

} // namespace tessera
