// GltfImporter errors: one hand-written file per defect (tests/loaders/data,
// made by generate.py), each refused with the right ImportError kind and the
// exact message "<file>: <JSON path>: <problem>".
#include "LoaderTestUtil.h"

#include <loaders/ImageIO.h>

using namespace loaders_test;
using Kind = tessera::loaders::ImportError::Kind;

namespace {

struct ErrorRow {
    const char* file;
    Kind kind;
    const char* jsonPath;
    const char* problem;
};

// clang-format off
const ErrorRow ERROR_ROWS[] = {
    {"invalid_json.gltf", Kind::Malformed, "",
     "invalid JSON at line 3, column 15: syntax error while parsing value - unexpected '}'; expected '[', '{', or a literal"},
    {"truncated.glb", Kind::Malformed, "", "truncated GLB: the header says 788 bytes, the file has 768"},
    {"bad_version.glb", Kind::Malformed, "", "unsupported GLB version 1 (expected 2)"},
    {"bad_length.glb", Kind::Malformed, "", "GLB length 780 in the header does not match the file size 788"},
    // Not the GLB magic: the file is read as JSON (the magic decides, not the extension).
    {"bad_magic.glb", Kind::Malformed, "",
     "invalid JSON at line 1, column 1: syntax error while parsing value - invalid literal; last read: 'g'"},
    {"missing_bin.gltf", Kind::NotFound, "/buffers/0/uri", "file 'missing.bin' not found"},
    {"missing_image.gltf", Kind::NotFound, "/images/0/uri", "file 'missing.png' not found"},
    {"escape_uri.gltf", Kind::Forbidden, "/buffers/0/uri", "URI '../outside.bin' leaves the asset's folder"},
    {"absolute_uri.gltf", Kind::Forbidden, "/buffers/0/uri",
     "URI '/etc/passwd' is an absolute path, outside the asset's folder"},
    {"http_uri.gltf", Kind::Forbidden, "/buffers/0/uri",
     "URI 'http://example.com/triangle.bin' has the scheme 'http:'; only relative file paths are allowed"},
    {"accessor_out_of_view.gltf", Kind::Malformed, "/accessors/1/count",
     "count 4 needs 48 bytes of bufferView 1, which has 36"},
    {"index_out_of_range.gltf", Kind::Malformed, "/meshes/0/primitives/0/indices",
     "accessor 0: index 3 (element 2) is out of range for 3 vertices"},
    {"huge_count.gltf", Kind::Malformed, "/accessors/1/count",
     "count 1000000000 needs 12000000000 bytes of bufferView 1, which has 36"},
    {"node_cycle.gltf", Kind::Malformed, "/nodes/1/children/0", "node 0 is its own ancestor (a cycle)"},
    {"unsupported_extension.gltf", Kind::UnsupportedRequiredExtension, "/extensionsRequired/0",
     "required extension 'KHR_texture_basisu' is not supported"},
};
// clang-format on

} // namespace

TEST_CASE("GltfErrors: each bad file gives its ImportError", "[loaders][gltf][errors]") {
    for (const ErrorRow& row : ERROR_ROWS) {
        const std::string file = data(row.file).string();
        INFO(row.file);
        try {
            tessera::loaders::importGltf(file);
            FAIL("no ImportError for " << row.file);
        } catch (const tessera::loaders::ImportError& e) {
            CHECK(e.kind() == row.kind);
            CHECK(e.file() == file);
            CHECK(e.jsonPath() == row.jsonPath);
            CHECK(e.problem() == row.problem);
            const std::string expected =
                file + (row.jsonPath[0] ? std::string(": ") + row.jsonPath : std::string()) + ": " + row.problem;
            CHECK(std::string(e.what()) == expected);
            CHECK(e.code() == tessera::ErrorCode::BadInput);
        }
    }
}

TEST_CASE("GltfErrors: a missing asset file is NotFound", "[loaders][gltf][errors]") {
    const std::string file = data("no_such_file.gltf").string();
    try {
        tessera::loaders::importGltf(file);
        FAIL("no ImportError");
    } catch (const tessera::loaders::ImportError& e) {
        CHECK(e.kind() == Kind::NotFound);
        CHECK(std::string(e.what()) == file + ": file not found");
    }
}

TEST_CASE("GltfErrors: the confinement can be lifted, network URIs cannot", "[loaders][gltf][errors]") {
    tessera::loaders::ImportOptions o;
    o.allowOutsideAssetFolder = true;
    // Outside the folder is now allowed: the file is simply not there.
    try {
        tessera::loaders::importGltf(data("escape_uri.gltf"), o);
        FAIL("no ImportError");
    } catch (const tessera::loaders::ImportError& e) {
        CHECK(e.kind() == Kind::NotFound);
        CHECK(e.problem() == "file '../outside.bin' not found");
    }
    try {
        tessera::loaders::importGltf(data("http_uri.gltf"), o);
        FAIL("no ImportError");
    } catch (const tessera::loaders::ImportError& e) {
        CHECK(e.kind() == Kind::Forbidden);
    }
}

TEST_CASE("GltfErrors: limits are checked before reading", "[loaders][gltf][errors]") {
    tessera::loaders::ImportOptions o;
    o.maxFileBytes = 40; // the .gltf itself is larger
    try {
        tessera::loaders::importGltf(data("triangle.gltf"), o);
        FAIL("no ImportError");
    } catch (const tessera::loaders::ImportError& e) {
        CHECK(e.kind() == Kind::LimitExceeded);
        CHECK(e.jsonPath() == "");
        CHECK(e.problem() == "the file is " + std::to_string(std::filesystem::file_size(data("triangle.gltf"))) +
                                 " bytes, more than maxFileBytes (40)");
    }
    tessera::loaders::ImportOptions t;
    t.maxTotalBytes = 40; // triangle.bin has 44 bytes
    try {
        tessera::loaders::importGltf(data("triangle.gltf"), t);
        FAIL("no ImportError");
    } catch (const tessera::loaders::ImportError& e) {
        CHECK(e.kind() == Kind::LimitExceeded);
        CHECK(e.jsonPath() == "/buffers/0");
        CHECK(e.problem() == "buffers and images need 44 bytes, more than maxTotalBytes (40)");
    }
    tessera::loaders::ImportOptions v;
    v.maxVertices = 2;
    try {
        tessera::loaders::importGltf(data("triangle.gltf"), v);
        FAIL("no ImportError");
    } catch (const tessera::loaders::ImportError& e) {
        CHECK(e.kind() == Kind::LimitExceeded);
        CHECK(e.jsonPath() == "/accessors/0/count");
        CHECK(e.problem() == "count 3 exceeds maxVertices (2)");
    }
}

TEST_CASE("ImageIO: unreadable images are ImportErrors naming the source", "[loaders][image]") {
    const std::uint8_t junk[] = {1, 2, 3, 4, 5, 6, 7, 8};
    try {
        tessera::loaders::readImage(std::span<const std::uint8_t>(junk), "scene.gltf", "/images/3/bufferView");
        FAIL("no ImportError");
    } catch (const tessera::loaders::ImportError& e) {
        CHECK(e.kind() == Kind::Malformed);
        CHECK(std::string(e.what()) ==
              "scene.gltf: /images/3/bufferView: cannot decode image: unrecognised image format");
    }
    CHECK_THROWS_AS(tessera::loaders::readImage(data("no_such_image.png")), tessera::loaders::ImportError);
}

TEST_CASE("ImageIO: write then read keeps the pixels", "[loaders][image]") {
    std::filesystem::create_directories(TESSERA_LOADERS_TEST_OUTPUT);
    const auto file = std::filesystem::path(TESSERA_LOADERS_TEST_OUTPUT) / "roundtrip.png";
    std::vector<std::uint8_t> pixels(3 * 2 * 4);
    for (std::size_t i = 0; i < pixels.size(); ++i) pixels[i] = std::uint8_t(i * 10);
    tessera::Image2D image(tessera::Image2D::RGBA, 3, 2, pixels);
    tessera::loaders::writeImage(image, file);
    auto back = tessera::loaders::readImage(file);
    CHECK(back->getFormat() == tessera::Image2D::RGBA);
    CHECK(back->getWidth() == 3);
    CHECK(back->getHeight() == 2);
    CHECK(back->pixels() == pixels);
    try {
        tessera::loaders::writeImage(image, "/nonexistent-dir/x.png");
        FAIL("no Error");
    } catch (const tessera::Error& e) {
        CHECK(e.code() == tessera::ErrorCode::Io);
        CHECK(std::string(e.what()).rfind("writeImage(): /nonexistent-dir/x.png: ", 0) == 0);
    }
}
