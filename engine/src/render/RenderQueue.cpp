// RenderQueue: traversal and sort; see RenderQueue.h and SortKey.h.
#include "render/RenderQueue.h"

#include "render/GeometryCache.h"
#include "render/SortKey.h"

#include <algorithm>

namespace tessera::render {

bool isBlended(const Appearance& appearance) noexcept {
    const auto& c = appearance.getCompositingMode();
    return c && c->getBlending() != CompositingMode::REPLACE;
}

void RenderQueue::build(const World& world, const glm::mat4& view, GeometryCache& geometry) {
    items_.clear();
    visit(world, view, 1.0f, geometry);
    std::stable_sort(items_.begin(), items_.end(),
                     [](const RenderItem& a, const RenderItem& b) { return a.sortKey < b.sortKey; });
}

void RenderQueue::visit(const Node& node, const glm::mat4& parentToEye, float alpha, GeometryCache& geometry) {
    if (!node.isRenderingEnabled()) return;
    const glm::mat4 toEye = parentToEye * node.getCompositeTransform();
    alpha *= node.getAlphaFactor();
    if (const auto* mesh = dynamic_cast<const Mesh*>(&node)) {
        const VertexStreams& s = geometry.streams(*mesh->getVertexBuffer());
        // Depth of the centre of the bounding box, along the view direction.
        const glm::vec3 centre = 0.5f * (s.boundsMin + s.boundsMax);
        const float distance = -(toEye * glm::vec4(centre, 1.0f)).z;
        for (int i = 0; i < mesh->getSubmeshCount(); ++i) {
            const auto& app = mesh->getAppearance(i);
            if (!app) continue; // M3G: a submesh without appearance is not rendered
            RenderItem item;
            item.sortKey = makeSortKey(app->getLayer(), isBlended(*app), distance,
                                       static_cast<std::uint32_t>(items_.size()));
            item.mesh = mesh;
            item.submesh = i;
            item.modelView = toEye;
            item.alphaFactor = alpha;
            item.scope = node.getScope();
            items_.push_back(item);
        }
    }
    if (const auto* group = dynamic_cast<const Group*>(&node))
        for (const auto& child : group->children()) visit(*child, toEye, alpha, geometry);
}

} // namespace tessera::render
