// IndexBuffer: a triangle, line or point list and the vertex count it needs.
#include <engine/IndexBuffer.h>

#include "detail/Check.h"
#include "scene/Duplicate.h"

#include <algorithm>

namespace tessera {

IndexBuffer::IndexBuffer(std::vector<std::uint32_t> triangleIndices) { assign(std::move(triangleIndices)); }

IndexBuffer::IndexBuffer(PrimitiveType type, std::vector<std::uint32_t> indices) {
    const char* call = "IndexBuffer::IndexBuffer()";
    detail::checkArgument(type == TRIANGLES || type == LINES || type == POINTS, call,
                          detail::concat("primitive type ", int(type), " is not TRIANGLES, LINES or POINTS"));
    if (type == TRIANGLES) {
        assign(std::move(indices));
        return;
    }
    detail::checkArgument(type == POINTS || indices.size() % 2 == 0, call,
                          detail::concat(indices.size(), " indices is not a whole number of lines"));
    type_ = type;
    indices_ = std::move(indices);
    required_ = indices_.empty() ? 0 : *std::max_element(indices_.begin(), indices_.end()) + 1;
    touch();
}

void IndexBuffer::assign(std::vector<std::uint32_t> triangleIndices) {
    detail::checkArgument(triangleIndices.size() % 3 == 0, "IndexBuffer::IndexBuffer()",
                          detail::concat(triangleIndices.size(), " indices is not a whole number of triangles"));
    indices_ = std::move(triangleIndices);
    required_ = indices_.empty() ? 0 : *std::max_element(indices_.begin(), indices_.end()) + 1;
    touch();
}

Ref<Object3D> IndexBuffer::duplicate() const { return detail::makeDuplicate(*this); }

} // namespace tessera
