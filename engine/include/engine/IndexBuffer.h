// IndexBuffer: which vertices of a VertexBuffer form a submesh's primitives —
// triangles, lines or points (M3G 2.0's IndexBuffer types TRIANGLES, LINES and
// POINT_SPRITES; here POINTS, drawn as GL points of the rasterizer's point size).
// Strips and fans are expanded into triangle lists by TriangleStripArray / the
// loaders, with GL's winding and with GL's provoking vertex (the last of each
// triangle) kept last; line strips and loops likewise into line lists, which keeps
// GL's provoking vertex (the second of each segment; the first vertex for a
// loop's closing segment). Only TRIANGLES are picked (Group::pick()): points and
// lines have no area for a ray to hit.
#pragma once

#include <engine/Object3D.h>

#include <cstdint>
#include <vector>

namespace tessera {

class IndexBuffer : public Object3D {
public:
    /// What the indices draw: every 3 a triangle, every 2 a line segment, each a point.
    enum PrimitiveType { TRIANGLES, LINES, POINTS };

    /// A triangle list; expects indices.size() to be a multiple of 3.
    explicit IndexBuffer(std::vector<std::uint32_t> triangleIndices);
    /// A list of `type`; expects indices.size() to be a multiple of 3 (TRIANGLES) or
    /// 2 (LINES); throws Error(InvalidArgument) otherwise or for an unknown type.
    IndexBuffer(PrimitiveType type, std::vector<std::uint32_t> indices);

    PrimitiveType getPrimitiveType() const noexcept { return type_; }

    int getIndexCount() const noexcept { return static_cast<int>(indices_.size()); }
    const std::vector<std::uint32_t>& indices() const noexcept { return indices_; }
    /// Largest index + 1 (0 when empty): the vertex count a buffer needs.
    std::uint32_t requiredVertexCount() const noexcept { return required_; }

    /// A copy of the index list (Object3D::duplicate()).
    Ref<Object3D> duplicate() const override;

protected:
    IndexBuffer() = default;
    void assign(std::vector<std::uint32_t> triangleIndices);

private:
    std::vector<std::uint32_t> indices_;
    std::uint32_t required_ = 0;
    PrimitiveType type_ = TRIANGLES;
};

} // namespace tessera
