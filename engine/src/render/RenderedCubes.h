// RenderedCubes: what Graphics3D::render(World) needs to keep the engine-rendered
// cube maps (TextureCube::setRenderSource; GLTF-MAPPING.md root `cubeMaps`
// `render`) up to date: which cubes the frame's appearances sample, the six
// face views, and whether anything a cube sees changed since it was rendered.
//
// "What it sees" is judged conservatively on the whole world: the revision of
// every object reachable from it through getReferences() (nodes, appearances,
// buffers, arrays, images, animation tracks…) — a setter anywhere bumps one —
// plus the viewpoint's world position. Two things are left out because they
// cannot change a face: the rendering camera (moving the main camera must not
// re-render reflections; it still counts when a texture uses it as projector),
// and the faces of rendered cubes, which the engine itself writes (else two
// cubes that see each other would re-render each other every frame; a cube so
// shows another one as it was when it was itself last rendered).
// Used only when some drawn appearance samples a rendered cube.
#pragma once

#include "render/RenderQueue.h"

#include <engine/Camera.h>
#include <engine/TextureCube.h>
#include <engine/World.h>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <memory>
#include <unordered_map>
#include <utility>
#include <vector>

namespace tessera::render {

/// The rendered cubes (a render viewpoint set) sampled by the appearances of
/// `queue`'s submeshes, each once, in order of first use.
std::vector<TextureCube*> renderedCubesOf(const RenderQueue& queue);

/// True when `appearance` samples `cube` on some unit.
bool samplesCube(const Appearance& appearance, const TextureCube* cube) noexcept;

/// The world-to-eye matrix of cube face `face` (TextureCube::Face order) seen from
/// `eye`: GL's cube-face cameras (+X, −X, +Z, −Z with −Y up; +Y with +Z up; −Y with
/// −Z up), whose pictures, read bottom row first, are GL's faces (s right, t up).
glm::mat4 cubeFaceView(int face, const glm::vec3& eye);

/// The (object, revision) pairs of everything reachable from `world`, in traversal
/// order, but `renderingCamera` (unless a texture references it) and rendered cubes' faces.
using SceneSignature = std::vector<std::pair<const Object3D*, unsigned>>;
SceneSignature sceneSignature(const World& world, const Camera* renderingCamera);

/// What each cube was last rendered from. Entries hold weak references.
class CubeRenderState {
public:
    /// True when `cube` was never rendered, or the signature or eye changed since.
    bool stale(const TextureCube& cube, const SceneSignature& signature, const glm::vec3& eye) const;
    void rendered(const TextureCube& cube, const SceneSignature& signature, const glm::vec3& eye);
    /// Forgets cubes that are gone.
    void collectGarbage();

private:
    struct Entry {
        std::weak_ptr<const Object3D> owner;
        unsigned revision = 0; // the cube's own: setRenderSource, filters, …
        SceneSignature signature;
        glm::vec3 eye{0.0f};
    };
    std::unordered_map<const TextureCube*, Entry> entries_;
};

} // namespace tessera::render
