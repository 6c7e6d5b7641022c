// Small glTF files for the TESSERA_m3g tests, written by the tests themselves:
// a unit quad ([-1, 1]² at z = 0, facing +Z, TEXCOORD_0 from the top-left) seen
// by an orthographic camera that exactly frames it, so that every pixel of a
// square render is the quad. Each test edits the JSON (materials, extensions)
// and imports it; helpers render and read pixels.
#pragma once

#include "LoaderTestUtil.h"

#include <loaders/ImageIO.h>

#include <engine/Graphics3D.h>
#include <engine/Image2D.h>

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>

#include <unistd.h>

namespace m3g_test {

using json = nlohmann::json;

inline std::filesystem::path folder() {
    const auto dir = std::filesystem::path(TESSERA_LOADERS_TEST_OUTPUT) / "m3g";
    std::filesystem::create_directories(dir);
    return dir;
}

/// Writes quad.bin (positions, normals, texcoords, indices). CTest runs the
/// test cases as parallel processes sharing this folder, so the file is
/// written under a name of this process's own and renamed into place (atomic):
/// a reader never sees it truncated by another test's rewrite.
inline void writeQuadBuffer() {
    const float pos[12] = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
    const float nrm[12] = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
    const float uv[8] = {0, 1, 1, 1, 1, 0, 0, 0};
    const std::uint16_t idx[6] = {0, 1, 2, 0, 2, 3};
    const auto tmp = folder() / ("quad.bin." + std::to_string(::getpid()));
    {
        std::ofstream f(tmp, std::ios::binary);
        f.write(reinterpret_cast<const char*>(pos), sizeof pos);
        f.write(reinterpret_cast<const char*>(nrm), sizeof nrm);
        f.write(reinterpret_cast<const char*>(uv), sizeof uv);
        f.write(reinterpret_cast<const char*>(idx), sizeof idx);
    }
    std::filesystem::rename(tmp, folder() / "quad.bin");
}

/// Nodes: 0 the quad (mesh 0, material 0), 1 the camera at z = 5. Material 0 is
/// unlit with baseColorFactor `color`.
inline json quad(std::array<float, 4> color = {1, 1, 1, 1}) {
    writeQuadBuffer();
    return json{
        {"asset", {{"version", "2.0"}}},
        {"scene", 0},
        {"scenes", {{{"nodes", {0, 1}}}}},
        {"nodes", {{{"mesh", 0}, {"name", "quad"}}, {{"camera", 0}, {"translation", {0, 0, 5}}, {"name", "cam"}}}},
        {"cameras",
         {{{"type", "orthographic"}, {"orthographic", {{"xmag", 1}, {"ymag", 1}, {"znear", 0.1}, {"zfar", 10}}}}}},
        {"meshes",
         {{{"primitives",
            {{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}, {"TEXCOORD_0", 2}}}, {"indices", 3}, {"material", 0}}}}}}},
        {"materials",
         {{{"pbrMetallicRoughness", {{"baseColorFactor", color}}}, {"extensions", {{"KHR_materials_unlit", json::object()}}}}}},
        {"extensionsUsed", {"TESSERA_m3g", "KHR_materials_unlit"}},
        {"buffers", {{{"uri", "quad.bin"}, {"byteLength", 140}}}},
        {"bufferViews",
         {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 48}},
          {{"buffer", 0}, {"byteOffset", 48}, {"byteLength", 48}},
          {{"buffer", 0}, {"byteOffset", 96}, {"byteLength", 32}},
          {{"buffer", 0}, {"byteOffset", 128}, {"byteLength", 12}}}},
        {"accessors",
         {{{"bufferView", 0}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}, {"min", {-1, -1, 0}},
           {"max", {1, 1, 0}}},
          {{"bufferView", 1}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}},
          {{"bufferView", 2}, {"componentType", 5126}, {"count", 4}, {"type", "VEC2"}},
          {{"bufferView", 3}, {"componentType", 5123}, {"count", 6}, {"type", "SCALAR"}}}},
    };
}

/// `o.extensions.TESSERA_m3g`, created when absent.
inline json& ext(json& o) { return o["extensions"]["TESSERA_m3g"]; }

/// Writes an image file (PNG) next to the glTF files and adds it as image and
/// texture (no sampler); returns the texture index (= the image index).
inline int addImage(json& doc, const std::string& name, tessera::Image2D::Format format, int w, int h,
                    std::vector<std::uint8_t> pixels) {
    tessera::loaders::writeImage(tessera::Image2D(format, w, h, std::move(pixels)), folder() / (name + ".png"));
    doc["images"].push_back({{"uri", name + ".png"}});
    doc["textures"].push_back({{"source", doc["images"].size() - 1}});
    return int(doc["images"].size()) - 1;
}

inline std::filesystem::path write(const json& doc, const std::string& name) {
    const auto file = folder() / (name + ".gltf");
    std::ofstream(file) << doc.dump(1);
    return file;
}

inline tessera::loaders::ImportResult load(const json& doc, const std::string& name) {
    return tessera::loaders::importGltf(write(doc, name));
}

/// The appearance of the quad (the first mesh).
inline tessera::Ref<tessera::Appearance> quadAppearance(tessera::loaders::ImportResult& r) {
    auto c = loaders_test::collect(*r.world);
    REQUIRE(!c.meshes.empty());
    return c.meshes[0]->getAppearance(0);
}

/// Renders the world into a size × size RGBA image.
inline tessera::Image2D render(tessera::World& world, int size = 8) {
    tessera::Image2D target(tessera::Image2D::RGBA, size, size);
    tessera::Graphics3D g(0);
    g.bindTarget(target);
    g.render(world);
    g.releaseTarget();
    return target;
}

inline std::array<int, 4> pixel(const tessera::Image2D& image, int x, int y) {
    const auto* p = image.pixels().data() + (std::size_t(y) * std::size_t(image.getWidth()) + std::size_t(x)) * 4;
    return {p[0], p[1], p[2], p[3]};
}

} // namespace m3g_test
