// The glTF workloads: a model of the corpus imported by the loaders and drawn by
// Graphics3D, captured as the rast::DrawCommand list the frame compiler issues.
// Replaying that list on a Rasterizer and on Mesa gives both renderers the very
// same commands: what the engine does before the rasterizer (traversal,
// culling, skinning, appearance compilation) is not timed on either side.
#include "perf/Workload.h"

#include <engine/DrawRecorder.h>
#include <engine/Graphics3D.h>
#include <engine/Image2D.h>
#include <loaders/GltfImporter.h>

#include <cstdio>
#include <stdexcept>
#include <system_error>

namespace tessera::bench::perf {
namespace {

/// Copies every clear and draw of one engine frame into a Workload. A DrawRecord's
/// vertex and index pointers are valid only during onDraw, so the arrays are
/// copied (each stream compacted to `components` floats per vertex); textures
/// are shared pointers in the Uniforms, which the copied command keeps alive.
class Capture : public DrawRecorder {
  public:
    explicit Capture(Workload& w) : w_(w) {}

    void onBeginFrame(const rast::Surfaces& s, const rast::Viewport& v) override {
        ++frames_;
        if (s.samples != 1)
            throw std::runtime_error("capture: a multisampled frame (the bench uses no ANTIALIAS)");
        // The planes the engine chose for this frame (it decides per frame, e.g. D32F
        // only when something tests depth): the replay uses the same formats.
        w_.target.width = s.width;
        w_.target.height = s.height;
        w_.target.color = s.color.format;
        w_.target.depth.reset();
        if (s.depth.values) w_.target.depth = s.depth.format;
        w_.operations.emplace_back(v);
    }

    void onClear(const rast::ClearParams& clear) override { w_.operations.emplace_back(clear); }

    void onDraw(const DrawRecord& record) override {
        rast::DrawCommand cmd = *record.command;
        rast::VertexInput& in = cmd.vertices;
        copyStream(in.position, in.vertexCount);
        copyStream(in.normal, in.vertexCount);
        copyStream(in.color, in.vertexCount);
        for (auto& t : in.texCoords)
            copyStream(t, in.vertexCount);
        copyStream(in.pointSize, in.vertexCount);
        if (cmd.indices)
            cmd.indices =
                w_.keepIndices(std::vector<std::uint32_t>(cmd.indices, cmd.indices + cmd.indexCount));
        w_.operations.emplace_back(std::move(cmd));
    }

    /// Draws as well: the engine's own image is compared with the replay's.
    bool rasterize() const override { return true; }

    int frames() const noexcept { return frames_; }

  private:
    void copyStream(rast::VertexStream& s, int vertexCount) {
        if (!s.data) return;
        const int stride = s.stride ? s.stride : s.components;
        std::vector<float> out;
        out.reserve(static_cast<std::size_t>(vertexCount) * static_cast<std::size_t>(s.components));
        for (int v = 0; v < vertexCount; ++v)
            for (int c = 0; c < s.components; ++c)
                out.push_back(s.data[static_cast<std::size_t>(v) * static_cast<std::size_t>(stride) +
                                     static_cast<std::size_t>(c)]);
        s.data = w_.keep(std::move(out));
        s.stride = 0;
    }

    Workload& w_;
    int frames_ = 0;
};

} // namespace

WorkloadPtr captureModel(const std::filesystem::path& corpus, const std::string& id,
                         const std::string& relativePath, int width, int height) {
    auto w = std::make_unique<Workload>();
    w->id = id;
    w->title = id + " (glTF)";
    w->group = Group::Model;
    w->targetRatio = 0.4;
    w->target.width = width;
    w->target.height = height;
    const std::filesystem::path file = corpus / relativePath;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) {
        w->skipped = "not found: " + file.string() +
                     " (the glTF corpus is absent: configure with TESSERA_GLTF_CORPUS_DIR or pass --corpus)";
        return w;
    }

    loaders::ImportOptions options;
    options.viewportAspect = static_cast<float>(width) / static_cast<float>(height);
    loaders::ImportResult scene = loaders::importGltf(file, options);
    Image2D image(Image2D::RGBA, width, height);
    Graphics3D g3d(2);
    g3d.bindTarget(image, true, 0); // no DITHER (Mesa refuses it), no ANTIALIAS
    // The first frame fills freshly allocated planes without clearing them; the
    // second is a steady-state frame with every clear, so that one is recorded.
    g3d.render(*scene.world);
    Capture capture(*w);
    g3d.setRecorder(&capture);
    g3d.render(*scene.world);
    g3d.setRecorder(nullptr);
    g3d.releaseTarget();
    if (capture.frames() != 1)
        throw std::runtime_error("capture of " + id + ": " + std::to_string(capture.frames()) +
                                 " rasterizer frames in one render (expected 1)");

    int draws = 0;
    for (const Operation& op : w->operations)
        draws += std::holds_alternative<rast::DrawCommand>(op) ? 1 : 0;
    w->description = relativePath + ": " + std::to_string(draws) + " draw(s), " +
                     (scene.defaultCamera ? "the engine's default camera" : "the file's first camera") +
                     (scene.defaultLight ? " and headlight" : "") +
                     ", as recorded from Graphics3D::render(World) (no DITHER hint: Mesa refuses dithering)";
    w->engineImage = image.pixels();
    return w;
}

} // namespace tessera::bench::perf
