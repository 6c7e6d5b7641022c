// tessera-fuzz-gltf: the libFuzzer target of the glTF importer. Each input is
// imported from memory twice: as it is (a .gltf's JSON, or a .glb when it starts
// with the GLB magic) and wrapped in a GLB container whose BIN chunk is
// tests/fuzz/assets/triangle.bin, so that mutated JSON also reaches the GLB path
// (buffer 0 without a uri). Both imports pretend to live in the asset folder
// (TESSERA_FUZZ_ASSET_DIR: a few small .bin/.png/.jpg files), so that mutated URIs
// reach real files, the confinement checks and the image decoder.
//
// The only outcome allowed besides success is an ImportError: any other exception
// escapes and aborts (libFuzzer reports it), as do sanitizer reports, hangs
// (-timeout) and allocations above -rss_limit_mb / -malloc_limit_mb. The limits
// are smaller than the defaults so that an input that passes them cannot make a
// legitimately large allocation look like a bug.
#include <loaders/GltfImporter.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <span>
#include <vector>

namespace {

namespace fs = std::filesystem;

const fs::path& assetFolder() {
    static const fs::path folder = TESSERA_FUZZ_ASSET_DIR;
    return folder;
}

tessera::loaders::ImportOptions fuzzOptions() {
    tessera::loaders::ImportOptions o;
    o.maxFileBytes = 1 << 20;
    o.maxTotalBytes = 4 << 20;
    o.maxVertices = 1 << 16;
    o.maxNodeDepth = 64;
    o.imageLimits.maxEdge = 1024;
    o.imageLimits.maxPixels = 1 << 18;
    return o;
}

std::vector<std::byte> readFile(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::vector<char> c((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::vector<std::byte> out(c.size());
    if (!c.empty()) std::memcpy(out.data(), c.data(), c.size());
    return out;
}

void putU32(std::vector<std::byte>& b, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) b.push_back(std::byte((v >> (8 * i)) & 0xFF));
}

/// A GLB 2.0 container (glTF 2.0 §4.4): the JSON chunk padded with spaces and the
/// BIN chunk padded with zeros, both to 4 bytes.
std::vector<std::byte> wrapInGlb(std::span<const std::byte> json, std::span<const std::byte> bin) {
    const std::size_t jsonPadded = (json.size() + 3) & ~std::size_t(3);
    const std::size_t binPadded = (bin.size() + 3) & ~std::size_t(3);
    std::vector<std::byte> b;
    b.reserve(28 + jsonPadded + binPadded);
    putU32(b, 0x46546C67); // "glTF"
    putU32(b, 2);
    putU32(b, std::uint32_t(28 + jsonPadded + binPadded));
    putU32(b, std::uint32_t(jsonPadded));
    putU32(b, 0x4E4F534A); // "JSON"
    b.insert(b.end(), json.begin(), json.end());
    b.resize(20 + jsonPadded, std::byte(' '));
    putU32(b, std::uint32_t(binPadded));
    putU32(b, 0x004E4942); // "BIN\0"
    b.insert(b.end(), bin.begin(), bin.end());
    b.resize(28 + jsonPadded + binPadded, std::byte(0));
    return b;
}

void importOnce(std::span<const std::byte> bytes, const char* name) {
    try {
        auto result = tessera::loaders::importGltf(bytes, assetFolder() / name, fuzzOptions());
        // The result must be usable: a world with the active camera among the cameras.
        if (!result.world || !result.world->getActiveCamera()) __builtin_trap();
    } catch (const tessera::loaders::ImportError&) {
        // Refusing bad input is the expected outcome.
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::vector<std::byte> bin = readFile(assetFolder() / "triangle.bin");
    const std::span<const std::byte> bytes(reinterpret_cast<const std::byte*>(data), size);
    importOnce(bytes, "fuzz.gltf");
    const bool glb = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
    if (!glb) importOnce(wrapInGlb(bytes, bin), "fuzz.glb");
    return 0;
}
