// GltfRoundTrip: importGltf → exportGltf → importGltf gives the same scene, for
// plain glTF content (Khronos samples and tests/loaders/data): the same nodes
// (names, transforms), vertex and index data, materials, textures (pixels and
// filters), cameras and lights, and the same 128×128 picture pixel for pixel.
// Also written as .glb. Corpus files are skipped with a warning when absent.
#include "LoaderTestUtil.h"
#include "SceneCompare.h"

#include <loaders/GltfExporter.h>

using namespace loaders_test;
using namespace tessera;
using namespace tessera::loaders;
namespace fs = std::filesystem;

namespace {

fs::path outputDir(const std::string& sub) {
    const fs::path dir = fs::path(TESSERA_LOADERS_TEST_OUTPUT) / "roundtrip" / sub;
    fs::create_directories(dir);
    return dir;
}

void roundTrip(const fs::path& source, const std::string& outName) {
    INFO("source " << source.string() << " → " << outName);
    auto first = importGltf(source);
    const fs::path out = outputDir(source.stem().string()) / outName;
    exportGltf(*first.world, out, exportOptionsFor(first));
    auto second = importGltf(out);

    CHECK(first.defaultCamera == second.defaultCamera);
    CHECK(first.defaultLight == second.defaultLight);
    CHECK(first.cameras.size() == second.cameras.size());
    CHECK(activeCameraIndex(*first.world) == activeCameraIndex(*second.world));
    compareNodes(*first.world, *second.world, "");

    const auto a = render128(*first.world);
    const auto b = render128(*second.world);
    CHECK(differingPixels(*a, *b) == 0);
    // The picture is not empty: the comparison compared something.
    int drawn = 0;
    for (std::size_t i = 3; i < a->pixels().size(); i += 4) drawn += a->pixels()[i] != 0;
    CHECK(drawn > 0);
}

} // namespace

TEST_CASE("GltfRoundTrip: Khronos sample models, .gltf and .glb", "[loaders][gltf][export]") {
    for (const char* model : {"BoxTextured/glTF/BoxTextured.gltf", "BoxVertexColors/glTF/BoxVertexColors.gltf",
                              "Cameras/glTF/Cameras.gltf", "MultipleScenes/glTF/MultipleScenes.gltf",
                              "OrientationTest/glTF/OrientationTest.gltf",
                              "TextureSettingsTest/glTF/TextureSettingsTest.gltf",
                              "VertexColorTest/glTF/VertexColorTest.gltf",
                              "AlphaBlendModeTest/glTF/AlphaBlendModeTest.gltf"}) {
        const auto file = sample(model);
        if (file.empty()) continue;
        roundTrip(file, "out.gltf");
        roundTrip(file, "out.glb");
    }
}

TEST_CASE("GltfRoundTrip: the loader's test data", "[loaders][gltf][export]") {
    for (const char* name : {"triangle.gltf", "triangle.glb", "box_no_camera.gltf", "strip_fan.gltf"}) {
        roundTrip(data(name), "out.gltf");
        roundTrip(data(name), "out.glb");
    }
}
