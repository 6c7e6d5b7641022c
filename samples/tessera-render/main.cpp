// tessera-render: renders one glTF 2.0 file (.gltf or .glb) to an image file.
//
//     tessera-render SCENE.gltf|SCENE.glb -o OUT.png [--size WxH] [--threads N]
//                    [--camera INDEX|NAME] [--repeat N] [--per-pixel-lighting]
//                    [--fog-distance z|radial] [--per-vertex-fog] [--antialias] [--dither]
//                    [--sort-opaque] [--no-culling] [--stats] [--time SECONDS [--animation INDEX]]
//
// Exit status: 0 on success; 2 for bad input (a file the importer refuses, or a
// bad command line) with one line on stderr naming the file, the JSON path and
// the problem; 1 for anything else (writing the image, an engine error).
#include <loaders/GltfImporter.h>
#include <loaders/ImageIO.h>

#include <engine/Graphics3D.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <exception>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace {

constexpr const char* USAGE =
    "usage: tessera-render SCENE.gltf|SCENE.glb -o OUT.png [--size WxH] [--threads N]\n"
    "                      [--camera INDEX|NAME] [--repeat N] [--per-pixel-lighting]\n"
    "                      [--fog-distance z|radial] [--per-vertex-fog] [--antialias] [--dither]\n"
    "                      [--sort-opaque] [--no-culling] [--stats] [--time SECONDS [--animation INDEX]]\n"
    "  -o, --output FILE   image to write (format from the extension: .png, .exr, .tif, ...)\n"
    "  --size WxH          image size in pixels (default 512x512)\n"
    "  --threads N         rendering threads (default: every hardware thread; 0 = calling thread)\n"
    "  --camera INDEX|NAME camera by index in traversal order or by name (default: the first)\n"
    "  --repeat N          render N frames and print the median time per frame\n"
    "  --per-pixel-lighting  the lighting equation per fragment (quality option)\n"
    "  --fog-distance z|radial  fog from |z_eye| (default) or the distance to the camera\n"
    "  --per-vertex-fog    fog factor per vertex, interpolated (fast option)\n"
    "  --antialias         4x multisampling (Graphics3D's ANTIALIAS hint)\n"
    "  --dither            ordered dithering (the DITHER hint)\n"
    "  --sort-opaque       opaque submeshes by state, then front to back, not in traversal order\n"
    "  --no-culling        no view-frustum culling (to measure it; the picture is the same)\n"
    "  --stats             print the last frame's counters as JSON on stdout (draws, triangles,\n"
    "                      fragments, nodes visited and culled, each fragment program's stages\n"
    "                      and fragments, the planes with their bytes allocated and touched)\n"
    "  --time SECONDS      pose the scene at this time of an animation (default: the stored pose)\n"
    "  --animation INDEX   the glTF animation --time plays (default 0)\n"
    "  -h, --help          print this help\n";

struct UsageError {
    std::string message;
};

struct Options {
    std::string scene, output;
    int width = 512, height = 512;
    int threads = -1;
    std::optional<std::string> camera;
    int repeat = 0;
    tessera::RenderQuality quality;
    int hints = 0;
    bool stats = false;
    std::optional<float> time;
    int animation = 0;
};

bool parseInt(const std::string& s, int& out) {
    const char* end = s.data() + s.size();
    auto [p, ec] = std::from_chars(s.data(), end, out);
    return ec == std::errc() && p == end;
}

Options parseArguments(int argc, char** argv, bool& help) {
    Options o;
    help = false;
    auto value = [&](int& i, const std::string& flag) -> std::string {
        if (i + 1 >= argc) throw UsageError{"option " + flag + " needs a value"};
        return argv[++i];
    };
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "-h" || a == "--help") {
            help = true;
            return o;
        } else if (a == "-o" || a == "--output") {
            o.output = value(i, a);
        } else if (a == "--size") {
            const std::string v = value(i, a);
            const auto x = v.find('x');
            if (x == std::string::npos || !parseInt(v.substr(0, x), o.width) ||
                !parseInt(v.substr(x + 1), o.height) || o.width < 1 || o.height < 1 || o.width > 8192 ||
                o.height > 8192)
                throw UsageError{"--size wants WxH with 1 ≤ W, H ≤ 8192, not '" + v + "'"};
        } else if (a == "--threads") {
            const std::string v = value(i, a);
            if (!parseInt(v, o.threads) || o.threads < 0 || o.threads > 1024)
                throw UsageError{"--threads wants a number ≥ 0, not '" + v + "'"};
        } else if (a == "--camera") {
            o.camera = value(i, a);
        } else if (a == "--per-pixel-lighting") {
            o.quality.perPixelLighting = true;
        } else if (a == "--antialias") {
            o.hints |= tessera::Graphics3D::ANTIALIAS;
        } else if (a == "--dither") {
            o.hints |= tessera::Graphics3D::DITHER;
        } else if (a == "--sort-opaque") {
            o.quality.sortOpaque = true;
        } else if (a == "--no-culling") {
            o.quality.culling = false;
        } else if (a == "--time") {
            const std::string v = value(i, a);
            char* end = nullptr;
            const float t = std::strtof(v.c_str(), &end);
            if (v.empty() || *end != '\0' || !std::isfinite(t))
                throw UsageError{"--time wants a number of seconds, not '" + v + "'"};
            o.time = t;
        } else if (a == "--animation") {
            const std::string v = value(i, a);
            if (!parseInt(v, o.animation) || o.animation < 0)
                throw UsageError{"--animation wants an index ≥ 0, not '" + v + "'"};
        } else if (a == "--stats") {
            o.stats = true;
        } else if (a == "--per-vertex-fog") {
            o.quality.perVertexFog = true;
        } else if (a == "--fog-distance") {
            const std::string v = value(i, a);
            if (v == "z") o.quality.fogDistance = tessera::RenderQuality::EYE_Z;
            else if (v == "radial") o.quality.fogDistance = tessera::RenderQuality::RADIAL;
            else throw UsageError{"--fog-distance wants z or radial, not '" + v + "'"};
        } else if (a == "--repeat") {
            const std::string v = value(i, a);
            if (!parseInt(v, o.repeat) || o.repeat < 1)
                throw UsageError{"--repeat wants a number ≥ 1, not '" + v + "'"};
        } else if (!a.empty() && a[0] == '-') {
            throw UsageError{"unknown option '" + a + "'"};
        } else if (o.scene.empty()) {
            o.scene = a;
        } else {
            throw UsageError{"more than one scene file ('" + o.scene + "', '" + a + "')"};
        }
    }
    if (o.scene.empty()) throw UsageError{"no scene file given"};
    if (o.output.empty()) throw UsageError{"no output file given (-o OUT.png)"};
    return o;
}

tessera::Camera* pickCamera(const tessera::loaders::ImportResult& scene, const std::string& which) {
    int index = -1;
    if (parseInt(which, index)) {
        if (index < 0 || std::size_t(index) >= scene.cameras.size())
            throw UsageError{"--camera " + which + ": the scene has " + std::to_string(scene.cameras.size()) +
                             " camera(s)"};
        return scene.cameras[std::size_t(index)];
    }
    for (tessera::Camera* c : scene.cameras)
        if (c->getName() == which) return c;
    throw UsageError{"--camera '" + which + "': no camera of that name"};
}

/// The frame's counters as JSON (one object, keys in a fixed order).
void printStats(const tessera::RenderStats& s) {
    nlohmann::ordered_json j;
    j["draws"] = s.drawCalls;
    j["triangles"] = {{"submitted", s.trianglesSubmitted}, {"culled", s.trianglesCulled},
                      {"clipped", s.trianglesClipped}};
    j["fragments"] = {{"shaded", s.fragmentsShaded}, {"written", s.fragmentsWritten}};
    j["nodes"] = {{"visited", s.nodesVisited}, {"culled", s.nodesCulled}, {"deformed", s.meshesDeformed}};
    j["samples"] = s.samples;
    j["colorBufferRead"] = s.colorBufferRead;
    j["programs"] = nlohmann::ordered_json::array();
    for (const auto& p : s.programs)
        j["programs"].push_back(
            {{"instance", p.instance}, {"stages", p.stages}, {"draws", p.draws}, {"fragments", p.fragments}});
    j["planes"] = nlohmann::ordered_json::array();
    for (const auto& p : s.planes)
        j["planes"].push_back(
            {{"name", p.name}, {"format", p.format}, {"bytes", p.bytes}, {"bytesTouched", p.bytesTouched}});
    std::printf("%s\n", j.dump(2).c_str());
}

int run(int argc, char** argv) {
    bool help = false;
    const Options o = parseArguments(argc, argv, help);
    if (help) {
        std::fputs(USAGE, stdout);
        return 0;
    }
    tessera::loaders::ImportOptions io;
    io.viewportAspect = float(o.width) / float(o.height);
    auto scene = tessera::loaders::importGltf(o.scene, io);
    if (o.time) {
        if (std::size_t(o.animation) >= scene.animations.size())
            throw UsageError{"--animation " + std::to_string(o.animation) + ": the scene has " +
                             std::to_string(scene.animations.size()) + " animation(s)"};
        scene.apply(std::size_t(o.animation), *o.time);
    }
    if (o.camera) {
        tessera::Camera* camera = pickCamera(scene, *o.camera);
        scene.world->setActiveCamera(camera);
        // The headlight follows the camera actually used.
        if (scene.headlight) {
            auto* from = dynamic_cast<tessera::Group*>(scene.headlight->getParent());
            auto* to = dynamic_cast<tessera::Group*>(camera->getParent());
            if (from && to && from != to) {
                tessera::Ref<tessera::Node> keep =
                    std::static_pointer_cast<tessera::Node>(scene.headlight->shared_from_this());
                from->removeChild(scene.headlight);
                to->addChild(keep);
            }
        }
    }

    tessera::Image2D target(tessera::Image2D::RGBA, o.width, o.height);
    tessera::Graphics3D g3d(o.threads);
    g3d.setQuality(o.quality);
    g3d.bindTarget(target, true, o.hints);
    const int frames = std::max(o.repeat, 1);
    std::vector<double> times;
    for (int f = 0; f < frames; ++f) {
        const auto t0 = std::chrono::steady_clock::now();
        g3d.render(*scene.world);
        const auto t1 = std::chrono::steady_clock::now();
        times.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    }
    g3d.releaseTarget();
    tessera::loaders::writeImage(target, o.output);
    if (o.stats) printStats(g3d.getStats());
    if (o.repeat > 0) {
        std::sort(times.begin(), times.end());
        const double median = times.size() % 2 ? times[times.size() / 2]
                                               : 0.5 * (times[times.size() / 2 - 1] + times[times.size() / 2]);
        std::printf("median %.3f ms per frame (%d frames, %dx%d, %d threads)\n", median, frames, o.width,
                    o.height, g3d.getThreadCount());
    }
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    try {
        return run(argc, argv);
    } catch (const UsageError& e) {
        std::fprintf(stderr, "tessera-render: %s\n%s", e.message.c_str(), USAGE);
        return 2;
    } catch (const tessera::loaders::ImportError& e) {
        std::fprintf(stderr, "tessera-render: %s\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "tessera-render: %s\n", e.what());
        return 1;
    } catch (...) {
        std::fprintf(stderr, "tessera-render: unknown error\n");
        return 1;
    }
}
