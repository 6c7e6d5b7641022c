// RenderedCubes: see RenderedCubes.h.
#include "render/RenderedCubes.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <unordered_set>

namespace tessera::render {
namespace {

const TextureCube* renderedCube(const Texture* t) {
    const auto* cube = dynamic_cast<const TextureCube*>(t);
    return cube && cube->getRenderViewpoint() ? cube : nullptr;
}

void walk(const Object3D* o, const Object3D* from, const Camera* renderingCamera,
          std::unordered_set<const Object3D*>& seen, SceneSignature& out) {
    if (!o) return;
    if (o == renderingCamera && !dynamic_cast<const Texture*>(from)) return; // not marked: a projector may still reach it
    if (!seen.insert(o).second) return;
    out.emplace_back(o, o->revision());
    const TextureCube* cube = dynamic_cast<const Texture*>(o) ? renderedCube(static_cast<const Texture*>(o)) : nullptr;
    for (const Object3D* r : o->getReferences()) {
        if (cube && dynamic_cast<const Image2D*>(r)) continue; // its faces: written by the engine
        walk(r, o, renderingCamera, seen, out);
    }
}

} // namespace

bool samplesCube(const Appearance& appearance, const TextureCube* cube) noexcept {
    for (int u = 0; u < Appearance::MAX_TEXTURE_UNITS; ++u)
        if (appearance.getTexture(u).get() == cube) return true;
    return false;
}

std::vector<TextureCube*> renderedCubesOf(const RenderQueue& queue) {
    std::vector<TextureCube*> out;
    for (const RenderItem& item : queue.items()) {
        if (!item.mesh) continue;
        const Appearance& app = *item.mesh->getAppearance(item.submesh);
        for (int u = 0; u < Appearance::MAX_TEXTURE_UNITS; ++u) {
            const Texture* t = app.getTexture(u).get();
            if (!t) continue;
            if (const TextureCube* cube = renderedCube(t)) {
                auto* c = const_cast<TextureCube*>(cube); // the engine writes its faces
                if (std::find(out.begin(), out.end(), c) == out.end()) out.push_back(c);
            }
        }
    }
    return out;
}

glm::mat4 cubeFaceView(int face, const glm::vec3& eye) {
    static const glm::vec3 forward[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    static const glm::vec3 up[6] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};
    const auto f = static_cast<std::size_t>(face);
    return glm::lookAt(eye, eye + forward[f], up[f]);
}

SceneSignature sceneSignature(const World& world, const Camera* renderingCamera) {
    SceneSignature out;
    std::unordered_set<const Object3D*> seen;
    walk(&world, nullptr, renderingCamera, seen, out);
    return out;
}

bool CubeRenderState::stale(const TextureCube& cube, const SceneSignature& signature, const glm::vec3& eye) const {
    const auto it = entries_.find(&cube);
    if (it == entries_.end()) return true;
    const Entry& e = it->second;
    const auto self = cube.weak_from_this();
    const bool same = !e.owner.expired() && !e.owner.owner_before(self) && !self.owner_before(e.owner);
    return !same || e.revision != cube.revision() || e.eye != eye || e.signature != signature;
}

void CubeRenderState::rendered(const TextureCube& cube, const SceneSignature& signature, const glm::vec3& eye) {
    Entry& e = entries_[&cube];
    e.owner = cube.weak_from_this();
    e.revision = cube.revision();
    e.signature = signature;
    e.eye = eye;
}

void CubeRenderState::collectGarbage() {
    std::erase_if(entries_, [](const auto& kv) { return kv.second.owner.expired(); });
}

} // namespace tessera::render
