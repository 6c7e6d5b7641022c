// RenderQueue: the frame's list of submeshes to draw, built by traversing a
// World with its inherited state (transform, alpha factor, rendering enable)
// and sorted by SortKey. Knows nothing of pixels; Graphics3D turns each item
// into one rasterizer draw call.
#pragma once

#include <engine/Mesh.h>
#include <engine/World.h>

#include <cstdint>
#include <glm/mat4x4.hpp>
#include <vector>

namespace tessera::render {

class GeometryCache;

struct RenderItem {
    std::uint64_t sortKey = 0;
    const Mesh* mesh = nullptr;
    int submesh = 0;
    glm::mat4 modelView{1.0f};  ///< object → eye
    float alphaFactor = 1.0f;   ///< product down the hierarchy
    int scope = -1;
};

class RenderQueue {
public:
    /// Collects every visible submesh of `world` (view: world → eye).
    void build(const World& world, const glm::mat4& view, GeometryCache& geometry);
    const std::vector<RenderItem>& items() const noexcept { return items_; }

private:
    void visit(const Node& node, const glm::mat4& toEye, float alpha, GeometryCache& geometry);
    std::vector<RenderItem> items_;
};

/// True when the appearance blends with the colour buffer.
bool isBlended(const Appearance& appearance) noexcept;

} // namespace tessera::render
