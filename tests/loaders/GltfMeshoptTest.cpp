// EXT_meshopt_compression: files built here with meshoptimizer's own encoder
// (vertex codec, index codecs, octahedral and exponential filters) over a
// fallback buffer that has no data at all; the imported vertices and indices
// must be the originals — exactly where the codec is lossless, within the
// filter's stated precision where it is not — and broken payloads or extension
// objects are refused with their JSON path.
#include "LoaderTestUtil.h"

#include <loaders/ImportError.h>

#include <engine/VertexArray.h>
#include <engine/VertexBuffer.h>

#include <meshoptimizer.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <functional>

using namespace loaders_test;
using tessera::loaders::ImportError;
using tessera::loaders::importGltf;
using json = nlohmann::json;
namespace fs = std::filesystem;

namespace {

/// The test mesh: a 4 × 5 grid of vertices on a bumpy surface.
struct Source {
    std::vector<float> positions, normals, uvs; // 3, 3 (unit), 2 per vertex
    std::vector<std::uint16_t> triangles;       // TRIANGLES
    std::vector<std::uint32_t> lines;           // LINES (INDICES codec)
    std::size_t vertices = 0;
};

Source makeSource() {
    Source s;
    const int W = 4, H = 5;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const float px = float(x) * 0.75f - 1.0f, py = float(y) * 0.5f - 1.0f;
            const float pz = 0.1f * float((x * 7 + y * 3) % 5) + 0.01f * float(x * y);
            s.positions.insert(s.positions.end(), {px, py, pz});
            glm::vec3 n = glm::normalize(glm::vec3(0.2f * float(x - 1), -0.1f * float(y - 2), 1.0f));
            s.normals.insert(s.normals.end(), {n.x, n.y, n.z});
            // Multiples of 1/16 have a 4-bit mantissa: the exponential filter keeps them exactly.
            s.uvs.insert(s.uvs.end(), {float(x) / 16.0f * 5.0f, float(y) * 0.1875f});
        }
    s.vertices = std::size_t(W * H);
    for (int y = 0; y + 1 < H; ++y)
        for (int x = 0; x + 1 < W; ++x) {
            const auto a = std::uint16_t(y * W + x), b = std::uint16_t(a + 1), c = std::uint16_t(a + W),
                       d = std::uint16_t(a + W + 1);
            s.triangles.insert(s.triangles.end(), {a, b, d, a, d, c});
        }
    for (std::uint32_t i = 0; i + 1 < s.vertices; i += 3) s.lines.insert(s.lines.end(), {i, i + 1});
    return s;
}

struct Encoded {
    std::vector<std::uint8_t> bytes;
    std::size_t count = 0, stride = 0;
    std::string mode, filter = "NONE";
};

Encoded encodeVertices(const void* data, std::size_t count, std::size_t stride) {
    Encoded e{std::vector<std::uint8_t>(meshopt_encodeVertexBufferBound(count, stride)), count, stride, "ATTRIBUTES"};
    e.bytes.resize(meshopt_encodeVertexBuffer(e.bytes.data(), e.bytes.size(), data, count, stride));
    return e;
}

/// Builds the file: buffer 0 the compressed bytes (a .bin), buffer 1 the fallback
/// with no uri. `edit` may change the JSON or the compressed bytes before writing.
fs::path build(const std::string& name, const std::function<void(json&, std::vector<std::uint8_t>&)>& edit = {}) {
    const Source s = makeSource();
    std::vector<Encoded> views;
    views.push_back(encodeVertices(s.positions.data(), s.vertices, 12));
    // Normals: octahedral, 8-bit, stride 4 (x, y, z = 127, w); read as normalized BYTE VEC3.
    std::vector<float> n4;
    for (std::size_t v = 0; v < s.vertices; ++v)
        n4.insert(n4.end(), {s.normals[3 * v], s.normals[3 * v + 1], s.normals[3 * v + 2], 0.0f});
    std::vector<std::int8_t> oct(s.vertices * 4);
    meshopt_encodeFilterOct(oct.data(), s.vertices, 4, 8, n4.data());
    views.push_back(encodeVertices(oct.data(), s.vertices, 4));
    views.back().filter = "OCTAHEDRAL";
    // Texture coordinates: exponential, 15-bit mantissa, stride 8 (both floats share it).
    std::vector<std::uint32_t> expo(s.vertices * 2);
    meshopt_encodeFilterExp(expo.data(), s.vertices, 8, 15, s.uvs.data());
    views.push_back(encodeVertices(expo.data(), s.vertices, 8));
    views.back().filter = "EXPONENTIAL";
    {
        std::vector<std::uint32_t> idx(s.triangles.begin(), s.triangles.end());
        Encoded e{std::vector<std::uint8_t>(meshopt_encodeIndexBufferBound(idx.size(), s.vertices)), idx.size(), 2,
                  "TRIANGLES"};
        e.bytes.resize(meshopt_encodeIndexBuffer(e.bytes.data(), e.bytes.size(), idx.data(), idx.size()));
        views.push_back(e);
    }
    {
        Encoded e{std::vector<std::uint8_t>(meshopt_encodeIndexSequenceBound(s.lines.size(), s.vertices)),
                  s.lines.size(), 4, "INDICES"};
        e.bytes.resize(meshopt_encodeIndexSequence(e.bytes.data(), e.bytes.size(), s.lines.data(), s.lines.size()));
        views.push_back(e);
    }

    json j;
    j["asset"] = {{"version", "2.0"}};
    j["extensionsUsed"] = {"EXT_meshopt_compression"};
    j["extensionsRequired"] = {"EXT_meshopt_compression"};
    std::vector<std::uint8_t> bin;
    std::size_t fallback = 0;
    j["bufferViews"] = json::array();
    for (const Encoded& e : views) {
        while (bin.size() % 4) bin.push_back(0);
        json ext = {{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", e.bytes.size()},
                    {"byteStride", e.stride}, {"count", e.count}, {"mode", e.mode}};
        if (e.filter != "NONE") ext["filter"] = e.filter;
        bin.insert(bin.end(), e.bytes.begin(), e.bytes.end());
        json v = {{"buffer", 1}, {"byteOffset", fallback}, {"byteLength", e.count * e.stride},
                  {"extensions", {{"EXT_meshopt_compression", ext}}}};
        if (e.mode == "ATTRIBUTES") v["byteStride"] = e.stride;
        fallback += (e.count * e.stride + 3) / 4 * 4;
        j["bufferViews"].push_back(v);
    }
    // POSITION's min/max must be the data's own (the importer checks them, as the validator does).
    glm::vec3 lo(std::numeric_limits<float>::infinity()), hi(-std::numeric_limits<float>::infinity());
    for (std::size_t i = 0; i + 2 < s.positions.size(); i += 3) {
        const glm::vec3 p(s.positions[i], s.positions[i + 1], s.positions[i + 2]);
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    j["accessors"] = {
        {{"bufferView", 0}, {"componentType", 5126}, {"count", s.vertices}, {"type", "VEC3"},
         {"min", {lo.x, lo.y, lo.z}}, {"max", {hi.x, hi.y, hi.z}}},
        {{"bufferView", 1}, {"componentType", 5120}, {"normalized", true}, {"count", s.vertices}, {"type", "VEC3"}},
        {{"bufferView", 2}, {"componentType", 5126}, {"count", s.vertices}, {"type", "VEC2"}},
        {{"bufferView", 3}, {"componentType", 5123}, {"count", s.triangles.size()}, {"type", "SCALAR"}},
        {{"bufferView", 4}, {"componentType", 5125}, {"count", s.lines.size()}, {"type", "SCALAR"}}};
    j["meshes"] = {{{"primitives",
                     {{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}, {"TEXCOORD_0", 2}}}, {"indices", 3}},
                      {{"attributes", {{"POSITION", 0}, {"NORMAL", 1}}}, {"indices", 4}, {"mode", 1}}}}}};
    j["nodes"] = {{{"mesh", 0}}};
    j["scenes"] = {{{"nodes", {0}}}};
    j["scene"] = 0;
    j["buffers"] = {{{"uri", "meshopt.bin"}, {"byteLength", bin.size()}},
                    {{"byteLength", fallback}, {"extensions", {{"EXT_meshopt_compression", {{"fallback", true}}}}}}};
    if (edit) edit(j, bin);
    j["buffers"][0]["byteLength"] = bin.size();

    const fs::path dir = fs::path(TESSERA_LOADERS_TEST_OUTPUT) / ("meshopt-" + name);
    fs::create_directories(dir);
    std::ofstream(dir / "meshopt.bin", std::ios::binary).write(reinterpret_cast<const char*>(bin.data()),
                                                                std::streamsize(bin.size()));
    std::ofstream(dir / "meshopt.gltf") << j.dump(1);
    return dir / "meshopt.gltf";
}

ImportError errorOf(const fs::path& file, const tessera::loaders::ImportOptions& o = {}) {
    try {
        importGltf(file, o);
    } catch (const ImportError& e) {
        return e;
    }
    FAIL("no ImportError for " << file);
    throw;
}

/// The offset in buffer 0 of view `v`'s compressed bytes.
std::size_t compressedOffset(const json& j, int v) {
    return j["bufferViews"][std::size_t(v)]["extensions"]["EXT_meshopt_compression"]["byteOffset"].get<std::size_t>();
}

} // namespace

TEST_CASE("GltfMeshopt: decoded vertices and indices are the encoder's input", "[loaders][gltf][meshopt]") {
    const Source s = makeSource();
    auto r = importGltf(build("ok"));
    auto c = collect(*r.world);
    REQUIRE(c.meshes.size() == 2);
    const auto& vb = *c.meshes[0]->getVertexBuffer();
    REQUIRE(vb.getVertexCount() == int(s.vertices));
    // The vertex codec is lossless: positions bit for bit.
    CHECK(vb.getPositions()->toFloats() == s.positions);
    CHECK(vb.getPositionScale() == 1.0f);
    CHECK(vb.getPositionBias() == glm::vec3(0.0f));
    // Exponential filter, 15-bit mantissa: k/16 values survive exactly.
    CHECK(vb.getTexCoords(0)->toFloats() == s.uvs);
    // Octahedral 8-bit: each normal within 0.02 of the original (the snorm step is 1/127).
    const auto normals = vb.getNormals()->toFloats();
    REQUIRE(normals.size() == s.normals.size());
    for (std::size_t i = 0; i < normals.size(); ++i) {
        INFO("normal component " << i);
        CHECK(std::fabs(normals[i] - s.normals[i]) < 0.02f);
    }
    // The TRIANGLES codec keeps every triangle, in order, but may rotate its
    // corners (which keeps the winding): compare each triangle from its smallest index.
    const auto& tri = c.meshes[0]->getIndexBuffer(0)->indices();
    REQUIRE(tri.size() == s.triangles.size());
    auto canonical = [](std::array<std::uint32_t, 3> t) {
        while (t[0] > t[1] || t[0] > t[2]) std::rotate(t.begin(), t.begin() + 1, t.end());
        return t;
    };
    for (std::size_t k = 0; k < tri.size(); k += 3) {
        INFO("triangle " << k / 3);
        CHECK(canonical({tri[k], tri[k + 1], tri[k + 2]}) ==
              canonical({s.triangles[k], s.triangles[k + 1], s.triangles[k + 2]}));
    }
    // The INDICES codec is lossless.
    CHECK(c.meshes[1]->getIndexBuffer(0)->getPrimitiveType() == tessera::IndexBuffer::LINES);
    CHECK(c.meshes[1]->getIndexBuffer(0)->indices() == s.lines);
}

TEST_CASE("GltfMeshopt: corrupt payloads are refused", "[loaders][gltf][meshopt][errors]") {
    const std::string ext0 = "/bufferViews/0/extensions/EXT_meshopt_compression";
    SECTION("vertex stream header byte") {
        const auto e = errorOf(build("header", [](json& j, std::vector<std::uint8_t>& bin) {
            bin[compressedOffset(j, 0)] = 0x00; // must be 0xa0
        }));
        CHECK(e.kind() == ImportError::Kind::Malformed);
        CHECK(e.jsonPath() == ext0);
    }
    SECTION("truncated vertex stream") {
        const auto e = errorOf(build("truncated", [](json& j, std::vector<std::uint8_t>&) {
            auto& x = j["bufferViews"][0]["extensions"]["EXT_meshopt_compression"];
            x["byteLength"] = x["byteLength"].get<int>() - 20;
        }));
        CHECK(e.jsonPath() == ext0);
    }
    SECTION("index stream header byte") {
        const auto e = errorOf(build("index-header", [](json& j, std::vector<std::uint8_t>& bin) {
            bin[compressedOffset(j, 3)] = 0x00; // must be 0xe1
        }));
        CHECK(e.jsonPath() == "/bufferViews/3/extensions/EXT_meshopt_compression");
    }
    SECTION("compressed range beyond its buffer") {
        const auto e = errorOf(build("range", [](json& j, std::vector<std::uint8_t>&) {
            j["bufferViews"][4]["extensions"]["EXT_meshopt_compression"]["byteOffset"] = 100000;
        }));
        CHECK(e.jsonPath() == "/bufferViews/4/extensions/EXT_meshopt_compression/byteLength");
    }
}

TEST_CASE("GltfMeshopt: invalid extension objects and limits", "[loaders][gltf][meshopt][errors]") {
    auto ext = [](json& j, int v) -> json& { return j["bufferViews"][std::size_t(v)]["extensions"]["EXT_meshopt_compression"]; };
    SECTION("count × byteStride differs from the view") {
        const auto e = errorOf(build("count", [&](json& j, std::vector<std::uint8_t>&) { ext(j, 0)["count"] = 19; }));
        CHECK(e.jsonPath() == "/bufferViews/0/extensions/EXT_meshopt_compression/count");
    }
    SECTION("unknown mode") {
        const auto e = errorOf(build("mode", [&](json& j, std::vector<std::uint8_t>&) { ext(j, 0)["mode"] = "VERTS"; }));
        CHECK(e.jsonPath() == "/bufferViews/0/extensions/EXT_meshopt_compression/mode");
    }
    SECTION("QUATERNION needs stride 8") {
        const auto e = errorOf(build("quat", [&](json& j, std::vector<std::uint8_t>&) { ext(j, 1)["filter"] = "QUATERNION"; }));
        CHECK(e.jsonPath() == "/bufferViews/1/extensions/EXT_meshopt_compression/byteStride");
    }
    SECTION("a filter on indices") {
        const auto e = errorOf(build("ifilter", [&](json& j, std::vector<std::uint8_t>&) { ext(j, 3)["filter"] = "EXPONENTIAL"; }));
        CHECK(e.jsonPath() == "/bufferViews/3/extensions/EXT_meshopt_compression/filter");
    }
    SECTION("an uncompressed view of the data-less fallback buffer") {
        const auto e = errorOf(build("plainview", [](json& j, std::vector<std::uint8_t>&) {
            j["bufferViews"].push_back({{"buffer", 1}, {"byteLength", 4}});
        }));
        CHECK(e.jsonPath() == "/bufferViews/5/buffer");
    }
    SECTION("a view count above maxVertices is refused before decoding") {
        // View 0 claims 80 positions (its stream holds 20; the accessors still use
        // 20): under maxVertices 72 — the largest accessor, 72 triangle indices — the
        // limit refuses the view before anything is decoded; under 80 it does not
        // (what the decoder then makes of the short stream is its business).
        const auto file = build("limit", [&](json& j, std::vector<std::uint8_t>&) {
            ext(j, 0)["count"] = 80;
            j["bufferViews"][0]["byteLength"] = 960;
            j["buffers"][1]["byteLength"] = 4096;
        });
        tessera::loaders::ImportOptions o;
        o.maxVertices = 72;
        const auto limited = errorOf(file, o);
        CHECK(limited.kind() == ImportError::Kind::LimitExceeded);
        CHECK(limited.jsonPath() == "/bufferViews/0/extensions/EXT_meshopt_compression/count");
        o.maxVertices = 80;
        try {
            importGltf(file, o);
        } catch (const ImportError& e) {
            CHECK(e.kind() != ImportError::Kind::LimitExceeded);
        }
    }
}
