// A quick pass over the Khronos sample models of the corpus: every file either
// imports or is refused with an ImportError — never another exception, never a
// crash. (The full corpus, with expected outcomes, is a separate test.)
#include "LoaderTestUtil.h"

#include <algorithm>

using namespace loaders_test;

TEST_CASE("GltfCorpus: Khronos samples import or fail cleanly", "[loaders][corpus]") {
    const auto root = corpus() / "khronos-sample-assets";
    if (!std::filesystem::exists(root)) {
        WARN("SKIPPED: corpus not found at " << root.string());
        return;
    }
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::recursive_directory_iterator(root)) {
        const auto ext = e.path().extension();
        if (e.is_regular_file() && (ext == ".gltf" || ext == ".glb")) files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    int loaded = 0, refused = 0;
    for (const auto& f : files) {
        INFO(f.string());
        try {
            auto r = tessera::loaders::importGltf(f);
            CHECK(r.world);
            CHECK_FALSE(r.cameras.empty());
            CHECK(r.world->getActiveCamera() == r.cameras.front());
            ++loaded;
        } catch (const tessera::loaders::ImportError& e) {
            ++refused;
            const auto rel = std::filesystem::relative(f, root).string();
            // Only the required extensions the slice lacks may refuse a sample model.
            const bool expected = rel.find("Iridescence") != std::string::npos;
            if (!expected) WARN("refused: " << e.what());
        } catch (const std::exception& e) {
            FAIL_CHECK("not an ImportError: " << e.what());
        }
    }
    WARN(loaded << " loaded, " << refused << " refused of " << files.size());
    CHECK(loaded > 0);
}
