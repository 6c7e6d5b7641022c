// GltfHostile: input made to hurt the importer — sizes forged to force huge
// allocations, hierarchies made to overflow the stack or loop, URIs made to escape
// the asset's folder — and the regression files of the crashes the fuzzer
// (tests/fuzz) found. Each must be refused with an ImportError naming the file, the
// JSON path and the problem, before anything is allocated from the forged size.
// The files are built here from a valid triangle (the same as data/triangle.gltf)
// with one defect each, and imported from memory (importGltf(bytes, name, …)) as if
// they were in tests/loaders/data, where triangle.bin lives.
#include "LoaderTestUtil.h"
#include "RenderCompare.h"

#include <loaders/GltfExporter.h>
#include <loaders/ImageIO.h>

#include <nlohmann/json.hpp>

#include <array>
#include <cstring>
#include <fstream>

using namespace loaders_test;
using tessera::loaders::ImportError;
using tessera::loaders::ImportOptions;
using Kind = ImportError::Kind;
using json = nlohmann::json;
namespace fs = std::filesystem;

namespace {

/// data/triangle.gltf: one triangle, indices and positions in triangle.bin (44 bytes).
json triangle() {
    return json::parse(R"({
      "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
      "nodes": [{"mesh": 0}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 1}, "indices": 0}]}],
      "buffers": [{"uri": "triangle.bin", "byteLength": 44}],
      "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 6},
                      {"buffer": 0, "byteOffset": 8, "byteLength": 36}],
      "accessors": [{"bufferView": 0, "componentType": 5123, "count": 3, "type": "SCALAR"},
                    {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3",
                     "min": [0, 0, 0], "max": [1, 1, 0]}]})");
}

tessera::loaders::ImportResult importJson(const json& doc, const fs::path& asFile,
                                          const ImportOptions& o = {}) {
    const std::string text = doc.dump();
    return tessera::loaders::importGltf(std::as_bytes(std::span(text.data(), text.size())), asFile, o);
}

/// The ImportError of importing `doc` as `asFile`, after checking that its message
/// is "<file>: <path>: <problem>".
ImportError refusal(const json& doc, const fs::path& asFile, const ImportOptions& o = {}) {
    try {
        importJson(doc, asFile, o);
    } catch (const ImportError& e) {
        CHECK(e.file() == asFile.string());
        CHECK(std::string(e.what()) == asFile.string() + (e.jsonPath().empty() ? "" : ": " + e.jsonPath()) +
                                           ": " + e.problem());
        return e;
    }
    FAIL("no ImportError");
    throw std::logic_error("unreachable");
}

ImportError refusal(const json& doc, const ImportOptions& o = {}) {
    return refusal(doc, data("hostile.gltf"), o);
}

std::string base64(const std::string& bytes) {
    static const char* a = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
        std::uint32_t v = 0;
        for (std::size_t k = 0; k < 3; ++k)
            v = v << 8 | (k < n ? static_cast<std::uint8_t>(bytes[i + k]) : 0u);
        for (std::size_t k = 0; k < 4; ++k) out += k <= n ? a[(v >> (18 - 6 * k)) & 63] : '=';
    }
    return out;
}

std::string fileBytes(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// CRC-32 of PNG chunks (ISO 3309 polynomial, reflected: 0xEDB88320; PNG spec §5.5).
std::uint32_t crc32(const std::string& s) {
    std::uint32_t c = 0xFFFFFFFFu;
    for (char ch : s) {
        c ^= static_cast<std::uint8_t>(ch);
        for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
    }
    return c ^ 0xFFFFFFFFu;
}

std::string be32(std::uint32_t v) {
    return {char(v >> 24), char((v >> 16) & 0xFF), char((v >> 8) & 0xFF), char(v & 0xFF)};
}

std::string pngChunk(const std::string& type, const std::string& body) {
    return be32(std::uint32_t(body.size())) + type + body + be32(crc32(type + body));
}

/// A 60-byte PNG whose IHDR says width × height RGBA8, with a few bytes of IDAT:
/// decoding it would need width × height × 4 bytes.
std::string forgedPng(std::uint32_t width, std::uint32_t height) {
    const std::string ihdr = be32(width) + be32(height) + std::string("\x08\x06\x00\x00\x00", 5);
    return std::string("\x89PNG\r\n\x1a\n", 8) + pngChunk("IHDR", ihdr) +
           pngChunk("IDAT", std::string("\x78\x9c\x03\x00\x00\x00\x00\x01", 8)) + pngChunk("IEND", "");
}

fs::path outputDir(const std::string& name) {
    const fs::path d = fs::path(TESSERA_LOADERS_TEST_OUTPUT) / "hostile" / name;
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

json textured(const std::string& imageUri) {
    json d = triangle();
    d["images"] = json::array({{{"uri", imageUri}}});
    d["textures"] = json::array({{{"source", 0}}});
    return d;
}

} // namespace

TEST_CASE("GltfHostile: the triangle the cases start from loads", "[loaders][gltf][hostile]") {
    const auto r = importJson(triangle(), data("hostile.gltf"));
    CHECK(collect(*r.world).meshes.size() == 1);
}

TEST_CASE("GltfHostile: an image header claiming 40000x40000 is refused before decoding",
          "[loaders][gltf][hostile]") {
    const std::string png = forgedPng(40000, 40000);
    REQUIRE(png.size() == 8 + 25 + 20 + 12);
    const std::string expected = "image is 40000x40000, larger than the limit of 8192 pixels per edge and " +
                                 std::to_string(8192LL * 8192LL) + " pixels";
    SECTION("as a file") {
        const fs::path dir = outputDir("forged-png");
        std::ofstream(dir / "huge.png", std::ios::binary) << png;
        fs::copy_file(data("triangle.bin"), dir / "triangle.bin");
        const auto e = refusal(textured("huge.png"), dir / "scene.gltf");
        CHECK(e.kind() == Kind::LimitExceeded);
        CHECK(e.jsonPath() == "/images/0/uri");
        CHECK(e.problem() == "image 'huge.png': " + expected);
    }
    SECTION("as a data URI") {
        const auto e = refusal(textured("data:image/png;base64," + base64(png)));
        CHECK(e.kind() == Kind::LimitExceeded);
        CHECK(e.jsonPath() == "/images/0/uri");
        CHECK(e.problem() == "image from a data URI: " + expected);
    }
    SECTION("smaller limits apply to width × height too") {
        const std::string small = forgedPng(300, 200); // 60000 pixels
        tessera::loaders::ImageLimits limits;
        limits.maxPixels = 59999;
        try {
            tessera::loaders::readImage(std::span(reinterpret_cast<const std::uint8_t*>(small.data()), small.size()),
                                        "mem", "/images/7/uri", limits);
            FAIL("no ImportError");
        } catch (const ImportError& e) {
            CHECK(e.kind() == Kind::LimitExceeded);
            CHECK(e.problem() ==
                  "image is 300x200, larger than the limit of 8192 pixels per edge and 59999 pixels");
        }
    }
}

TEST_CASE("GltfHostile: an accessor without a bufferView is held to maxVertices",
          "[loaders][gltf][hostile]") {
    // No data bounds this count (the accessor is all zeros): only maxVertices does,
    // and it must stop the 10^12 × 12-byte allocation.
    json d = triangle();
    d["accessors"][1].erase("bufferView");
    d["accessors"][1]["count"] = 1000000000000LL;
    const auto e = refusal(d);
    CHECK(e.kind() == Kind::LimitExceeded);
    CHECK(e.jsonPath() == "/accessors/1/count");
    CHECK(e.problem() == "count 1000000000000 exceeds maxVertices (16777216)");
}

TEST_CASE("GltfHostile: maxTotalBytes counts every buffer and image", "[loaders][gltf][hostile]") {
    json d = triangle();
    d["buffers"].push_back({{"uri", "triangle.bin"}, {"byteLength", 44}});
    d["buffers"].push_back({{"uri", "triangle.bin"}, {"byteLength", 40}});
    ImportOptions o;
    o.maxTotalBytes = 44 + 44 + 39; // the third buffer crosses it
    const auto e = refusal(d, o);
    CHECK(e.kind() == Kind::LimitExceeded);
    CHECK(e.jsonPath() == "/buffers/2");
    CHECK(e.problem() == "buffers and images need 128 bytes, more than maxTotalBytes (127)");
    o.maxTotalBytes = 128;
    CHECK_NOTHROW(importJson(d, data("hostile.gltf"), o));
}

TEST_CASE("GltfHostile: decoded pixels count towards maxTotalBytes", "[loaders][gltf][hostile]") {
    // Three images naming one small PNG: the files fit the limit, their pixels do not.
    const fs::path dir = outputDir("many-images");
    fs::copy_file(data("triangle.bin"), dir / "triangle.bin");
    std::vector<std::uint8_t> pixels(16 * 16 * 4, 200);
    tessera::loaders::writeImage(tessera::Image2D(tessera::Image2D::RGBA, 16, 16, pixels), dir / "small.png");
    const std::int64_t png = std::int64_t(fs::file_size(dir / "small.png"));
    json d = textured("small.png");
    d["images"].push_back({{"uri", "small.png"}});
    d["images"].push_back({{"uri", "small.png"}});
    const std::int64_t files = 44 + 3 * png, decoded = 16 * 16 * 4;
    ImportOptions o;
    o.maxTotalBytes = files + 2 * decoded - 1; // the second image's pixels cross it
    const auto e = refusal(d, dir / "scene.gltf", o);
    CHECK(e.kind() == Kind::LimitExceeded);
    CHECK(e.jsonPath() == "/images/1/uri");
    CHECK(e.problem() == "image 'small.png': buffers and images need " + std::to_string(files + 2 * decoded) +
                             " bytes, more than maxTotalBytes (" + std::to_string(o.maxTotalBytes) + ")");
    o.maxTotalBytes = files + 3 * decoded;
    CHECK_NOTHROW(importJson(d, dir / "scene.gltf", o));
}

TEST_CASE("GltfHostile: maxFileBytes applies to the files a URI names", "[loaders][gltf][hostile]") {
    ImportOptions o;
    // The limit lets the JSON itself through; the buffer file is one byte larger.
    o.maxFileBytes = std::int64_t(triangle().dump().size());
    json d = triangle();
    const fs::path dir = outputDir("big-bin");
    std::ofstream(dir / "big.bin", std::ios::binary) << std::string(std::size_t(o.maxFileBytes) + 1, '\0');
    d["buffers"][0]["uri"] = "big.bin";
    const auto e = refusal(d, dir / "scene.gltf", o);
    CHECK(e.kind() == Kind::LimitExceeded);
    CHECK(e.jsonPath() == "/buffers/0/uri");
    CHECK(e.problem() == "file 'big.bin' is " + std::to_string(o.maxFileBytes + 1) +
                             " bytes, more than maxFileBytes (" + std::to_string(o.maxFileBytes) + ")");
}

namespace {

/// A chain of `n` nodes; node k's child is node k+1 (forward) or node k−1 (backward,
/// the root is node n−1), with the triangle on the deepest node.
json chain(int n, bool backward) {
    json d = triangle();
    d["nodes"] = json::array();
    for (int k = 0; k < n; ++k) {
        json node = json::object();
        const int child = backward ? k - 1 : k + 1;
        if (child >= 0 && child < n) node["children"] = json::array({child});
        d["nodes"].push_back(node);
    }
    d["nodes"][backward ? 0 : n - 1]["mesh"] = 0;
    d["scenes"][0]["nodes"] = json::array({backward ? n - 1 : 0});
    return d;
}

} // namespace

TEST_CASE("GltfHostile: a 2000-deep chain is refused by maxNodeDepth, loads when allowed",
          "[loaders][gltf][hostile]") {
    for (const bool backward : {false, true}) {
        INFO("backward " << backward);
        const auto e = refusal(chain(2000, backward));
        CHECK(e.kind() == Kind::LimitExceeded);
        // The first node with 1024 ancestors: index 1024 forward, 2000 − 1 − 1024 backward.
        CHECK(e.jsonPath() == (backward ? "/nodes/975" : "/nodes/1024"));
        CHECK(e.problem() == "the node hierarchy is deeper than maxNodeDepth (1024)");
        ImportOptions o;
        o.maxNodeDepth = 2000;
        const auto r = importJson(chain(2000, backward), data("hostile.gltf"), o);
        CHECK(collect(*r.world).meshes.size() == 1);
        // And the engine draws it: nothing on the way (import, transforms, traversal)
        // needs a call stack as deep as the hierarchy's ~2000 frames of a sanitizer build.
        auto image = std::make_shared<tessera::Image2D>(tessera::Image2D::RGBA, 32, 32);
        tessera::Graphics3D g3d(1);
        g3d.bindTarget(*image);
        g3d.render(*r.world);
        g3d.releaseTarget();
        CHECK(coveredPixels(*image) > 0);
        // Written back and read again: the writer copes with the depth too, under ASan.
        const auto file = std::filesystem::path(TESSERA_LOADERS_TEST_OUTPUT) / "hostile-chain.glb";
        tessera::loaders::exportGltf(*r.world, file, tessera::loaders::exportOptionsFor(r));
        const auto back = tessera::loaders::importGltf(file, o);
        CHECK(collect(*back.world).meshes.size() == 1);
    }
}

TEST_CASE("GltfHostile: cycles and shared children are refused", "[loaders][gltf][hostile]") {
    SECTION("a node that is its own child") {
        json d = triangle();
        d["nodes"][0]["children"] = json::array({0});
        const auto e = refusal(d);
        CHECK(e.kind() == Kind::Malformed);
        CHECK(e.jsonPath() == "/nodes/0/children/0");
        CHECK(e.problem() == "node 0 is its own child");
    }
    SECTION("a cycle of three nodes that no scene reaches") {
        json d = triangle();
        d["nodes"].push_back({{"children", {2}}}); // 1 → 2 → 3 → 1
        d["nodes"].push_back({{"children", {3}}});
        d["nodes"].push_back({{"children", {1}}});
        const auto e = refusal(d);
        CHECK(e.kind() == Kind::Malformed);
        CHECK(e.jsonPath() == "/nodes/3/children/0");
        CHECK(e.problem() == "node 1 is its own ancestor (a cycle)");
    }
    SECTION("a node with two parents") {
        json d = triangle();
        d["nodes"].push_back({{"children", {0}}});
        d["nodes"].push_back({{"children", {0}}});
        d["scenes"][0]["nodes"] = json::array({1, 2});
        const auto e = refusal(d);
        CHECK(e.kind() == Kind::Malformed);
        CHECK(e.jsonPath() == "/nodes/2/children/0");
        CHECK(e.problem() == "node 0 is already a child of node 1");
    }
}

TEST_CASE("GltfHostile: data URIs must be base64 of exactly byteLength bytes", "[loaders][gltf][hostile]") {
    const std::string bin = fileBytes(data("triangle.bin"));
    REQUIRE(bin.size() == 44);
    const std::string prefix = "data:application/octet-stream;base64,";
    auto withUri = [&](const std::string& uri, std::int64_t length) {
        json d = triangle();
        d["buffers"][0] = {{"uri", uri}, {"byteLength", length}};
        return d;
    };
    CHECK_NOTHROW(importJson(withUri(prefix + base64(bin), 44), data("hostile.gltf")));
    SECTION("not base64") {
        const auto e = refusal(withUri(prefix + "AAAA*AAA", 6));
        CHECK(e.kind() == Kind::Malformed);
        CHECK(e.jsonPath() == "/buffers/0/uri");
        CHECK(e.problem() == "data URI is not valid base64");
    }
    SECTION("padding in the middle") {
        const auto e = refusal(withUri(prefix + "AA==AAAA", 4));
        CHECK(e.jsonPath() == "/buffers/0/uri");
        CHECK(e.problem() == "data URI is not valid base64");
    }
    SECTION("not base64-encoded at all") {
        const auto e = refusal(withUri("data:application/octet-stream,plain", 5));
        CHECK(e.kind() == Kind::Unsupported);
        CHECK(e.jsonPath() == "/buffers/0/uri");
        CHECK(e.problem() == "only base64 data URIs are supported");
    }
    SECTION("fewer bytes than byteLength") {
        const auto e = refusal(withUri(prefix + base64(bin.substr(0, 42)), 44));
        CHECK(e.kind() == Kind::Malformed);
        CHECK(e.jsonPath() == "/buffers/0/byteLength");
        CHECK(e.problem() == "buffer declares 44 bytes, the data URI has 42");
    }
    SECTION("more bytes than byteLength") {
        const auto e = refusal(withUri(prefix + base64(bin + "ab"), 44));
        CHECK(e.kind() == Kind::Malformed);
        CHECK(e.jsonPath() == "/buffers/0/byteLength");
        CHECK(e.problem() == "buffer declares 44 bytes, the data URI has 46");
    }
}

TEST_CASE("GltfHostile: URIs cannot leave the asset's folder unless allowed", "[loaders][gltf][hostile]") {
    // The asset pretends to live in data/sub/, one level below triangle.bin.
    const fs::path asset = data("sub") / "hostile.gltf";
    ImportOptions outside;
    outside.allowOutsideAssetFolder = true;
    auto withUri = [](const std::string& uri) {
        json d = triangle();
        d["buffers"][0]["uri"] = uri;
        return d;
    };
    struct Row {
        std::string uri;
        Kind kind;
        std::string problem;
        bool loadsWhenAllowed;
    };
    const std::string absolute = fs::absolute(data("triangle.bin")).lexically_normal().string();
    const Row rows[] = {
        {"../triangle.bin", Kind::Forbidden, "URI '../triangle.bin' leaves the asset's folder", true},
        {"%2e%2e/triangle.bin", Kind::Forbidden, "URI '../triangle.bin' leaves the asset's folder", true},
        {"%2E%2E%2Ftriangle.bin", Kind::Forbidden, "URI '../triangle.bin' leaves the asset's folder", true},
        {"x/../../triangle.bin", Kind::Forbidden, "URI 'x/../../triangle.bin' leaves the asset's folder", true},
        {absolute, Kind::Forbidden, "URI '" + absolute + "' is an absolute path, outside the asset's folder", true},
        {"file:" + absolute, Kind::Forbidden,
         "URI 'file:" + absolute + "' has the scheme 'file:'; only relative file paths are allowed", false},
        {"file:///etc/passwd", Kind::Forbidden,
         "URI 'file:///etc/passwd' has the scheme 'file:'; only relative file paths are allowed", false},
        {"http://example.com/triangle.bin", Kind::Forbidden,
         "URI 'http://example.com/triangle.bin' has the scheme 'http:'; only relative file paths are allowed",
         false},
        {"%2e%2", Kind::Malformed, "URI '%2e%2' has an invalid percent-encoding", false},
    };
    for (const Row& row : rows) {
        INFO(row.uri);
        const auto e = refusal(withUri(row.uri), asset);
        CHECK(e.kind() == row.kind);
        CHECK(e.jsonPath() == "/buffers/0/uri");
        CHECK(e.problem() == row.problem);
        if (row.loadsWhenAllowed) {
            const auto r = importJson(withUri(row.uri), asset, outside);
            CHECK(collect(*r.world).meshes.size() == 1);
        } else {
            CHECK(refusal(withUri(row.uri), asset, outside).kind() == row.kind);
        }
    }
}

TEST_CASE("GltfHostile: a symbolic link in the folder cannot point outside it", "[loaders][gltf][hostile]") {
    const fs::path root = outputDir("symlink");
    fs::create_directories(root / "asset" / "inner");
    fs::copy_file(data("triangle.bin"), root / "secret.bin");
    fs::copy_file(data("triangle.bin"), root / "asset" / "inner" / "real.bin");
    fs::create_symlink("../secret.bin", root / "asset" / "link.bin");
    fs::create_symlink("inner/real.bin", root / "asset" / "inside.bin");
    fs::create_directory_symlink("..", root / "asset" / "up");
    const fs::path asset = root / "asset" / "scene.gltf";
    auto withUri = [](const std::string& uri) {
        json d = triangle();
        d["buffers"][0]["uri"] = uri;
        return d;
    };
    for (const std::string uri : {"link.bin", "up/secret.bin"}) {
        INFO(uri);
        const auto e = refusal(withUri(uri), asset);
        CHECK(e.kind() == Kind::Forbidden);
        CHECK(e.jsonPath() == "/buffers/0/uri");
        CHECK(e.problem() == "URI '" + uri + "' leads outside the asset's folder through a symbolic link");
        ImportOptions outside;
        outside.allowOutsideAssetFolder = true;
        CHECK(collect(*importJson(withUri(uri), asset, outside).world).meshes.size() == 1);
    }
    // A link that stays inside the folder is followed.
    CHECK(collect(*importJson(withUri("inside.bin"), asset).world).meshes.size() == 1);
}

// --- Regressions: inputs that crashed or hung before their fix -----------------------

TEST_CASE("GltfHostile: JSON nested deeper than 256 levels is refused before tinygltf parses it",
          "[loaders][gltf][hostile]") {
    // tinygltf converts "extras" recursively: 100000 nested arrays overflowed the
    // stack inside it (a segmentation fault, also outside the importer).
    const std::string deep = R"({"asset": {"version": "2.0"}, "extras": )" + std::string(100000, '[') +
                             std::string(100000, ']') + "}";
    const fs::path name = data("deep.gltf");
    try {
        tessera::loaders::importGltf(std::as_bytes(std::span(deep.data(), deep.size())), name);
        FAIL("no ImportError");
    } catch (const ImportError& e) {
        CHECK(e.kind() == Kind::LimitExceeded);
        CHECK(e.jsonPath() == "");
        // The root object is level 1, so the 256th '[' (at column 41 + 255) is level 257.
        CHECK(e.problem() == "the JSON nests deeper than 256 levels (line 1, column 296)");
    }
    // data/deep_extras.gltf (generate_hostile.py): 300 nested arrays under extras/nested.
    const std::string file = data("deep_extras.gltf").string();
    try {
        tessera::loaders::importGltf(file);
        FAIL("no ImportError");
    } catch (const ImportError& e) {
        CHECK(e.kind() == Kind::LimitExceeded);
        // Line 2 is ` "extras": {"nested": [[…`: '{' at column 12 is level 2, the first '['
        // at column 23 level 3, so level 257 is at column 23 + 254.
        CHECK(std::string(e.what()) == file + ": the JSON nests deeper than 256 levels (line 2, column 277)");
    }
    // Strings may hold any number of brackets, and 256 levels are allowed.
    json d = triangle();
    d["extras"] = {{"text", std::string(1000, '[')}};
    json nested = json::array();
    for (int k = 0; k < 253; ++k) nested = json::array({nested}); // 254 arrays below root and extras: 256 levels
    d["extras"]["deep"] = nested;
    CHECK_NOTHROW(importJson(d, data("hostile.gltf")));
}

TEST_CASE("GltfHostile: PNG colour profiles are not given to OpenImageIO", "[loaders][gltf][hostile]") {
    // OpenImageIO 2.4 overflowed a heap buffer decoding a malformed iCCP profile
    // (found by the fuzzer; data/fuzz_png_iccp_overflow.glb is its input, run it in
    // an ASan build). The importer refuses or loads it; nothing else may happen.
    const std::string file = data("fuzz_png_iccp_overflow.glb").string();
    try {
        tessera::loaders::importGltf(file);
    } catch (const ImportError& e) {
        CHECK(e.file() == file);
    }
    // A PNG with a garbage iCCP chunk after IHDR decodes to the pixels it holds.
    const fs::path dir = outputDir("iccp");
    std::vector<std::uint8_t> pixels(3 * 2 * 4);
    for (std::size_t i = 0; i < pixels.size(); ++i) pixels[i] = std::uint8_t(7 * i + 1);
    tessera::loaders::writeImage(tessera::Image2D(tessera::Image2D::RGBA, 3, 2, pixels), dir / "plain.png");
    const std::string plain = fileBytes(dir / "plain.png");
    const std::size_t afterIhdr = 8 + 8 + 13 + 4;
    REQUIRE(plain.substr(12, 4) == "IHDR");
    // iCCP: profile name, NUL, compression method 0, then a "compressed profile" of
    // zlib header + bytes that claim a profile far larger than they are.
    const std::string iccp = pngChunk("iCCP", std::string("evil\0\0", 6) + "\x78\x9c" + std::string(64, '\xff'));
    const std::string evil = plain.substr(0, afterIhdr) + iccp + plain.substr(afterIhdr);
    const auto decoded = tessera::loaders::readImage(
        std::span(reinterpret_cast<const std::uint8_t*>(evil.data()), evil.size()), "mem", "/images/0");
    CHECK(decoded->getWidth() == 3);
    CHECK(decoded->pixels() == pixels);
}
