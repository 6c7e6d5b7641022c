// Graphics3D: binds a render target and renders Worlds into it (M3G 1.1).
// Unlike M3G's singleton, any number of Graphics3D objects may exist, each with
// its own rasterizer and worker threads. A frame:
//
//     tessera::Graphics3D g3d(threads);
//     g3d.bindTarget(image);          // an RGBA or RGB Image2D
//     g3d.render(world);              // background, then every visible submesh
//     g3d.releaseTarget();            // image now holds the picture
//
// The depth buffer is owned by Graphics3D; bindTarget() sets it to 1 (a fresh
// target, GLTF-MAPPING.md §3.7). render(World) clears as the World's
// Background says — colour (or the background image) and depth each if enabled;
// without a Background, colour (0, 0, 0, 0) and depth, as M3G's default.
#pragma once

#include <engine/Image2D.h>
#include <engine/World.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace tessera {

/// What the last render() did (from the frame compiler and the rasterizer).
struct RenderStats {
    std::uint64_t drawCalls = 0;
    std::uint64_t trianglesSubmitted = 0;
    std::uint64_t trianglesCulled = 0;
    std::uint64_t trianglesClipped = 0;
    std::uint64_t fragmentsShaded = 0;
    std::uint64_t fragmentsWritten = 0;
    /// One fragment program of the frame: the template instance that ran it, the
    /// stages it runs (e.g. "interpolate texture0:modulate depth depthwrite
    /// colorwrite:rgba8"), the draws that chose it and the fragments it shaded.
    struct Program {
        std::string instance, stages;
        std::uint64_t draws = 0, fragments = 0;
    };
    std::vector<Program> programs;
    /// One plane of the target: "color" or "depth", its format, its bytes.
    struct Plane {
        std::string name, format;
        std::uint64_t bytes = 0;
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
};

class Graphics3D {
public:
    /// threads = 0 renders on the calling thread; negative uses every hardware thread.
    explicit Graphics3D(int threads = -1);
    ~Graphics3D();
    Graphics3D(const Graphics3D&) = delete;
    Graphics3D& operator=(const Graphics3D&) = delete;

    /// Expects a mutable RGBA or RGB image and no target already bound. The viewport
    /// becomes the whole image.
    void bindTarget(Image2D& target, bool depthBuffer = true);
    void releaseTarget();
    Image2D* getTarget() const noexcept;

    /// Expects width, height > 0. Origin at the top-left of the target.
    void setViewport(int x, int y, int width, int height);
    /// Expects both in [0, 1].
    void setDepthRange(float near, float far);

    /// Renders `world` from its active camera. Throws IllegalState when no target is
    /// bound or the world has no active camera in it.
    void render(World& world);

    void setQuality(const RenderQuality& quality) noexcept;
    const RenderQuality& getQuality() const noexcept;

    const RenderStats& getStats() const noexcept;
    int getThreadCount() const noexcept;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace tessera
