// tessera-render --time / --animation: a triangle that an animation moves out of
// the default camera's view renders pixels at 0 s and none at 1 s; a bad
// --animation or --time is a usage error (exit 2).
#include "GltfTestFile.h"
#include "LoaderTestUtil.h"

#include <loaders/ImageIO.h>

#include <cstdlib>
#include <sys/wait.h>

using namespace loaders_test;

namespace {

int render(const std::filesystem::path& scene, const std::filesystem::path& out, const std::string& extra) {
    const std::string cmd = std::string("'") + TESSERA_RENDER_EXE + "' '" + scene.string() + "' -o '" + out.string() +
                            "' --size 32x32 --threads 1 " + extra + " 2>/dev/null";
    const int raw = std::system(cmd.c_str());
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

int litPixels(const std::filesystem::path& png) {
    auto image = tessera::loaders::readImage(png);
    const auto& px = image->pixels();
    const std::size_t bpp = px.size() / std::size_t(image->getWidth() * image->getHeight());
    int n = 0;
    for (std::size_t i = 0; i < px.size(); i += bpp) n += (px[i] | px[i + 1] | px[i + 2]) != 0;
    return n;
}

} // namespace

TEST_CASE("AnimationCli: --time poses the scene, bad values exit 2", "[loaders][cli][animation]") {
    GltfTestFile f;
    const int pos = f.floats({-1, -1, 0, 1, -1, 0, 0, 1, 0}, "VEC3");
    f.doc["meshes"] = {{{"primitives", {{{"attributes", {{"POSITION", pos}}}}}}}};
    f.doc["nodes"] = {{{"mesh", 0}}};
    f.doc["scenes"] = {{{"nodes", {0}}}};
    // At 1 s the triangle is 1000 units to the side: out of the default camera's view.
    f.doc["animations"] = {{{"samplers", {{{"input", f.floats({0, 1}, "SCALAR")},
                                           {"output", f.floats({0, 0, 0, 1000, 0, 0}, "VEC3")}}}},
                            {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}}}}}};
    const auto scene = f.write("cli_animated.gltf");
    const auto out = std::filesystem::path(TESSERA_LOADERS_TEST_OUTPUT) / "cli_animated.png";
    REQUIRE(render(scene, out, "") == 0);
    const int still = litPixels(out);
    CHECK(still > 50);
    REQUIRE(render(scene, out, "--time 0") == 0);
    CHECK(litPixels(out) == still);
    REQUIRE(render(scene, out, "--time 1 --animation 0") == 0);
    CHECK(litPixels(out) == 0);
    CHECK(render(scene, out, "--time 0.5 --animation 1") == 2);
    CHECK(render(scene, out, "--time soon") == 2);
    CHECK(render(scene, out, "--animation -1") == 2);
}
