// Whole-scene renders against goldens, and thread-count determinism of a full
// frame. Goldens are 256×256 PNGs in tests/golden/; TESSERA_UPDATE_GOLDEN=1
// rewrites them (look at them before committing).
#include "support/ImageCompare.h"

#include <engine/Graphics3D.h>
#include <loaders/GltfImporter.h>

#include <catch2/catch.hpp>

#include <filesystem>

using namespace tessera;
namespace fs = std::filesystem;

namespace {

// Lighting and fog call powf/expf, whose last bit may differ between libm
// builds; one such bit can move a channel by one step after rounding. So a golden
// allows 1 LSB per channel, and almost never (mean ≤ 0.01).
constexpr test::Tolerance LIBM_TOLERANCE{1, 0.01};

Ref<Image2D> render(const fs::path& scene, int threads, int size = 256) {
    loaders::ImportOptions options;
    options.viewportAspect = 1.0f;
    auto result = loaders::importGltf(scene, options);
    auto image = std::make_shared<Image2D>(Image2D::RGBA, size, size);
    Graphics3D g3d(threads);
    g3d.bindTarget(*image);
    g3d.render(*result.world);
    g3d.releaseTarget();
    return image;
}

void checkGolden(const fs::path& scene, const std::string& golden) {
    INFO("scene " << scene);
    const auto image = render(scene, 2);
    const auto r = test::compareWithGolden(*image, golden, LIBM_TOLERANCE);
    INFO(r.summary);
    CHECK(r.passed);
}

fs::path corpus() { return fs::path(TESSERA_GLTF_CORPUS_DIR); }

} // namespace

TEST_CASE("Render: our textured, lit sample scene", "[render][golden]") {
    checkGolden(fs::path(TESSERA_ASSETS_DIR) / "scenes/textured-lit.gltf", "textured-lit");
}

TEST_CASE("Render: Khronos sample models", "[render][golden][corpus]") {
    const fs::path root = corpus() / "khronos-sample-assets";
    if (!fs::exists(root)) {
        WARN("corpus not found at " << root << ": skipped");
        return;
    }
    checkGolden(root / "Box/glTF/Box.gltf", "khronos-box");
    checkGolden(root / "BoxTextured/glTF/BoxTextured.gltf", "khronos-box-textured");
    checkGolden(root / "BoxVertexColors/glTF/BoxVertexColors.gltf", "khronos-box-vertex-colors");
    checkGolden(root / "Cameras/glTF/Cameras.gltf", "khronos-cameras");
}

TEST_CASE("Render: a frame is bit-identical for 0, 1 and 2 threads", "[render][threads]") {
    const fs::path scene = fs::path(TESSERA_ASSETS_DIR) / "scenes/textured-lit.gltf";
    const auto a = render(scene, 0, 200), b = render(scene, 1, 200), c = render(scene, 2, 200);
    REQUIRE(a->pixels() == b->pixels());
    REQUIRE(a->pixels() == c->pixels());
    // The frame is not empty: some pixels are lit.
    std::size_t nonBlack = 0;
    for (std::size_t i = 0; i < a->pixels().size(); i += 4)
        nonBlack += (a->pixels()[i] | a->pixels()[i + 1] | a->pixels()[i + 2]) != 0;
    REQUIRE(nonBlack > a->pixels().size() / 4 / 4);
}
