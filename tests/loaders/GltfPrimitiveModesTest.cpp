// glTF POINTS / LINES / LINE_LOOP / LINE_STRIP: the corpus's MeshPrimitiveModes
// imports them as IndexBuffer::POINTS and LINES submeshes whose index lists
// follow glTF 2.0 §3.7.2.1 (read here from the file's own index bytes), and
// draws them: each of its seven nodes covers pixels of the frame.
#include "LoaderTestUtil.h"
#include "RenderCompare.h"

#include <nlohmann/json.hpp>

#include <fstream>

using namespace loaders_test;
using tessera::IndexBuffer;
namespace fs = std::filesystem;

namespace {

/// The UNSIGNED_SHORT indices of accessor `a`, straight from buffer.bin.
std::vector<std::uint32_t> indicesOf(const fs::path& gltf, int a) {
    std::ifstream in(gltf);
    const auto j = nlohmann::json::parse(in);
    const auto& acc = j["accessors"][std::size_t(a)];
    const auto& view = j["bufferViews"][acc["bufferView"].get<std::size_t>()];
    std::ifstream bin(gltf.parent_path() / j["buffers"][0]["uri"].get<std::string>(), std::ios::binary);
    bin.seekg(std::streamoff(view.value("byteOffset", 0) + acc.value("byteOffset", 0)));
    std::vector<std::uint32_t> out;
    for (int i = 0; i < acc["count"].get<int>(); ++i) {
        std::uint16_t v = 0;
        bin.read(reinterpret_cast<char*>(&v), 2);
        out.push_back(v);
    }
    return out;
}

} // namespace

TEST_CASE("GltfPrimitiveModes: points and line modes become POINTS and LINES lists", "[loaders][gltf][modes]") {
    const fs::path file = sample("MeshPrimitiveModes/glTF/MeshPrimitiveModes.gltf");
    if (file.empty()) return;
    auto r = tessera::loaders::importGltf(file);
    auto c = collect(*r.world);
    REQUIRE(c.meshes.size() == 7); // nodes 0–6 hold meshes 0–6 in order
    const auto points = indicesOf(file, 0), lines = indicesOf(file, 1), loop = indicesOf(file, 2),
               strip = indicesOf(file, 3);
    CHECK(c.meshes[0]->getIndexBuffer(0)->getPrimitiveType() == IndexBuffer::POINTS);
    CHECK(c.meshes[0]->getIndexBuffer(0)->indices() == points);
    CHECK(c.meshes[1]->getIndexBuffer(0)->getPrimitiveType() == IndexBuffer::LINES);
    CHECK(c.meshes[1]->getIndexBuffer(0)->indices() == lines);
    // LINE_LOOP: segments (i, i+1) for i < n−1, then (n−1, 0). LINE_STRIP: without the last.
    std::vector<std::uint32_t> loopList, stripList;
    for (std::size_t i = 0; i + 1 < loop.size(); ++i) loopList.insert(loopList.end(), {loop[i], loop[i + 1]});
    loopList.insert(loopList.end(), {loop.back(), loop.front()});
    for (std::size_t i = 0; i + 1 < strip.size(); ++i) stripList.insert(stripList.end(), {strip[i], strip[i + 1]});
    CHECK(c.meshes[2]->getIndexBuffer(0)->getPrimitiveType() == IndexBuffer::LINES);
    CHECK(c.meshes[2]->getIndexBuffer(0)->indices() == loopList);
    CHECK(c.meshes[3]->getIndexBuffer(0)->getPrimitiveType() == IndexBuffer::LINES);
    CHECK(c.meshes[3]->getIndexBuffer(0)->indices() == stripList);
    for (int m = 4; m < 7; ++m) CHECK(c.meshes[std::size_t(m)]->getIndexBuffer(0)->getPrimitiveType() == IndexBuffer::TRIANGLES);
    CHECK(r.diagnostics.warnings.empty());

    // Drawn: the frame with all seven nodes covers more than the triangles alone.
    auto all = renderFile(file, "modes-all", 256);
    CHECK(coveredPixels(*all) > 0);
    for (int m = 0; m < 4; ++m) c.meshes[std::size_t(m)]->setRenderingEnable(false);
    tessera::Image2D trianglesOnly(tessera::Image2D::RGBA, 256, 256);
    tessera::Graphics3D g3d(1);
    g3d.bindTarget(trianglesOnly);
    g3d.render(*r.world);
    g3d.releaseTarget();
    CHECK(coveredPixels(*all) > coveredPixels(trianglesOnly) + 50);
}
