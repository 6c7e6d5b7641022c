// Graphics3D: binds a render target and renders into it (M3G 1.1), in
// retained mode (render(World), render(Node, Transform)) or immediate mode
// (render(VertexBuffer, IndexBuffer, Appearance, Transform) with the camera and
// lights set here). Unlike M3G's singleton, any number of Graphics3D objects
// may exist, each with its own rasterizer and worker threads. A frame:
//
//     tessera::Graphics3D g3d(threads);
//     g3d.bindTarget(image, true, Graphics3D::ANTIALIAS);  // an RGBA or RGB Image2D
//     g3d.render(world);              // background, then every visible submesh
//     g3d.releaseTarget();            // image now holds the picture
//
// Each render call is one rasterizer frame and leaves the target image complete.
// The planes it needs are decided per call from what it draws ("only the effects
// a scene calls for"): a depth plane only when something tests or writes depth,
// a stencil plane only when an appearance has a Stencil, four samples only with
// the ANTIALIAS hint. They are owned here and kept between calls while the
// target is bound; a plane first needed by a later call starts as a fresh
// target's would (depth 1, stencil 0; GLTF-MAPPING.md §3.7). render(World)
// clears as the World's Background says — colour (or the background image) and
// depth each if enabled; without a Background, colour (0, 0, 0, 0) and depth —
// and the stencil plane to 0. Cube maps the engine renders (TextureCube::
// setRenderSource) are drawn by render(World) into their faces first, with
// their own planes; a DrawRecorder sees the main pass only.
#pragma once

#include <engine/Appearance.h>
#include <engine/DrawRecorder.h>
#include <engine/Image2D.h>
#include <engine/IndexBuffer.h>
#include <engine/Light.h>
#include <engine/Transform.h>
#include <engine/VertexBuffer.h>
#include <engine/World.h>

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace tessera {

/// What the last render call did (from the frame compiler and the rasterizer).
struct RenderStats {
    std::uint64_t drawCalls = 0;
    std::uint64_t trianglesSubmitted = 0;
    std::uint64_t trianglesCulled = 0;
    std::uint64_t trianglesClipped = 0;
    std::uint64_t fragmentsShaded = 0;
    std::uint64_t fragmentsWritten = 0;
    std::uint64_t nodesVisited = 0;   ///< rendering-enabled nodes the traversal reached
    std::uint64_t nodesCulled = 0;    ///< nodes whose bounding box was outside the view frustum
    std::uint64_t meshesDeformed = 0; ///< skinned or morphed meshes whose vertices were recomputed (inputs changed)
    /// Submeshes whose dot3 bump-light colours were recomputed (Texture::setBumpLight;
    /// 0 in a frame where nothing they depend on changed).
    std::uint64_t bumpColorsComputed = 0;
    /// Cube-map faces rendered by render(World) before its main pass
    /// (TextureCube::setRenderSource; 6 per cube re-rendered, 0 when nothing changed).
    std::uint64_t cubeFacesRendered = 0;
    int samples = 1;                  ///< samples per pixel of the frame's planes
    bool colorBufferRead = false;     ///< some draw reads the colour buffer (blending, logic op)
    /// One fragment program of the frame: the template instance that ran it, the
    /// stages it runs (e.g. "interpolate texture0:modulate depth depthwrite
    /// colorwrite:rgba8"), the draws that chose it and the fragments it shaded.
    struct Program {
        std::string instance, stages;
        std::uint64_t draws = 0, fragments = 0;
    };
    std::vector<Program> programs;
    /// One plane of the frame: "color", "depth" or "stencil", its format, the bytes
    /// allocated, and the bytes touched — cleared, plus each shaded fragment's reads
    /// and writes by its program's stages (an upper bound: every shaded fragment is
    /// counted as reaching every stage), plus the multisample resolve.
    struct Plane {
        std::string name, format;
        std::uint64_t bytes = 0;
        std::uint64_t bytesTouched = 0;
    };
    std::vector<Plane> planes;
};

/// Quality options of the fixed-function pipeline (what the accuracy report
/// measures): none changes what a scene means, only how exactly it is computed.
struct RenderQuality {
    enum FogDistance { EYE_Z, RADIAL };
    /// The lighting equation per fragment instead of per vertex (smooth shading).
    bool perPixelLighting = false;
    /// Fog from |z_eye| (GL's usual choice) or the radial distance to the camera.
    FogDistance fogDistance = EYE_Z;
    /// Fog factor per vertex, interpolated (the fast option) instead of per fragment.
    bool perVertexFog = false;
    /// Opaque submeshes grouped by state and drawn front to back instead of in
    /// traversal order (GLTF-MAPPING.md §1's exact order). Fewer state changes;
    /// a depth tie between coplanar opaque surfaces may resolve differently.
    bool sortOpaque = false;
    /// View-frustum culling on bounding boxes (never changes a pixel; off to measure it).
    bool culling = true;
};

class Graphics3D {
public:
    /// bindTarget hints (M3G's values).
    enum Hint { ANTIALIAS = 2, DITHER = 4, TRUE_COLOR = 8, OVERWRITE = 16 };

    /// threads = 0 renders on the calling thread; negative uses every hardware thread.
    explicit Graphics3D(int threads = -1);
    ~Graphics3D();
    Graphics3D(const Graphics3D&) = delete;
    Graphics3D& operator=(const Graphics3D&) = delete;

    /// Expects a mutable RGBA or RGB image, no target already bound, and hints
    /// made of the Hint bits. The viewport becomes the whole image.
    ///   ANTIALIAS   4× multisampling (rotated grid), resolved into the image after each call.
    ///   DITHER      ordered dithering of every draw and clear.
    ///   TRUE_COLOR  accepted: targets are always rendered at 8 bits per channel.
    ///   OVERWRITE   the caller will overwrite the whole target: with ANTIALIAS its old
    ///               content is not loaded into the samples (they start at 0).
    void bindTarget(Image2D& target, bool depthBuffer = true, int hints = 0);
    void releaseTarget();
    Image2D* getTarget() const noexcept;
    int getHints() const noexcept;
    bool isDepthBufferEnabled() const noexcept;

    /// Expects width, height > 0. Origin at the top-left of the target.
    void setViewport(int x, int y, int width, int height);
    int getViewportX() const noexcept;
    int getViewportY() const noexcept;
    int getViewportWidth() const noexcept;
    int getViewportHeight() const noexcept;
    /// Expects both in [0, 1].
    void setDepthRange(float near, float far);
    float getDepthRangeNear() const noexcept;
    float getDepthRangeFar() const noexcept;

    /// Clears the viewport as `background` says (null: colour (0, 0, 0, 0) and depth),
    /// for immediate mode. Throws IllegalState when no target is bound.
    void clear(const Background* background);

    /// Renders `world` from its active camera. Throws IllegalState when no target is
    /// bound or the world has no active camera in it.
    void render(World& world);
    /// Renders `node` (a Mesh, a Sprite3D or a Group) and its descendants with `transform` from the
    /// node's local coordinates to world coordinates (its own and its ancestors'
    /// transforms are not applied), from the camera and lights set by setCamera and
    /// addLight. No clear. Throws IllegalState without a target or a camera.
    void render(Node& node, const Transform& transform);
    /// Immediate mode: draws `triangles` of `vertices` with `appearance` and the
    /// object-to-world `transform`, lit by the lights set here whose scope shares a
    /// bit with `scope`. No clear. Throws IllegalState without a target or camera,
    /// IllegalArgument when an index is beyond the vertex buffer.
    void render(const VertexBuffer& vertices, const IndexBuffer& triangles, const Appearance& appearance,
                const Transform& transform, int scope = -1);

    /// The camera for render(Node) and immediate mode, with its camera-to-world
    /// transform (null transform: identity). The camera need not be in any tree.
    void setCamera(Camera* camera, const Transform* transform);
    Camera* getCamera(Transform* transform = nullptr) const;
    /// Adds a light (with its light-to-world transform; null: identity) and returns its
    /// index. At most 8 non-AMBIENT lights are used, in index order.
    int addLight(Light* light, const Transform* transform);
    /// Replaces light `index` (null light removes it from lighting but keeps the index).
    void setLight(int index, Light* light, const Transform* transform);
    void resetLights() noexcept;
    int getLightCount() const noexcept;
    Light* getLight(int index, Transform* transform = nullptr) const;

    /// M3G's getProperties(): "supportAntialiasing", "supportTrueColor",
    /// "supportDithering", "supportMipmapping", "supportPerspectiveCorrection",
    /// "supportLocalCameraLighting" (1 = true), "maxLights", "maxViewportWidth",
    /// "maxViewportHeight", "maxViewportDimension", "maxTextureDimension",
    /// "maxSpriteCropDimension", "maxTransformsPerVertex", "numTextureUnits".
    static std::map<std::string, int> getProperties();

    void setQuality(const RenderQuality& quality) noexcept;
    const RenderQuality& getQuality() const noexcept;

    /// Sends every frame's clears and draws to `recorder` (not owned; null: none).
    /// A recorder whose rasterize() is false replaces the rasterizer.
    void setRecorder(DrawRecorder* recorder) noexcept;

    const RenderStats& getStats() const noexcept;
    int getThreadCount() const noexcept;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace tessera
