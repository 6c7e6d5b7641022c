// Buffers and accessors: every accessor gets its own bufferView in the one
// buffer, 4-byte aligned (glTF 2.0 §3.6.2.4: an accessor's offset must be a
// multiple of its component size; 4 covers float and uint32). Floats are copied
// bit for bit, so what the importer reads is exactly what the engine had.
#include "ExportState.h"

#include <algorithm>
#include <cstring>
#include <limits>

namespace tessera::loaders::gltf::exporter {

namespace {

int addView(State& s, const void* data, std::size_t size, int target) {
    while (s.bin.size() % 4 != 0) s.bin.push_back(0);
    const std::size_t offset = s.bin.size();
    s.bin.resize(offset + size);
    std::memcpy(s.bin.data() + offset, data, size);
    json view = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", size}};
    if (target != 0) view["target"] = target;
    return s.append("bufferViews", std::move(view));
}

const char* typeName(int components) {
    switch (components) {
    case 1: return "SCALAR";
    case 2: return "VEC2";
    case 3: return "VEC3";
    case 4: return "VEC4";
    default: return "MAT4";
    }
}

} // namespace

int writeFloatAccessor(State& s, const std::vector<float>& values, int components, bool minMax, int target) {
    const std::size_t count = values.size() / std::size_t(components);
    const int view = addView(s, values.data(), values.size() * sizeof(float), target);
    json a = {{"bufferView", view}, {"componentType", 5126}, {"count", count}, {"type", typeName(components)}};
    if (minMax) {
        std::vector<float> lo(std::size_t(components), std::numeric_limits<float>::infinity());
        std::vector<float> hi(std::size_t(components), -std::numeric_limits<float>::infinity());
        for (std::size_t i = 0; i < count; ++i)
            for (std::size_t c = 0; c < std::size_t(components); ++c) {
                lo[c] = std::min(lo[c], values[i * std::size_t(components) + c]);
                hi[c] = std::max(hi[c], values[i * std::size_t(components) + c]);
            }
        a["min"] = numbers(lo, "an accessor minimum");
        a["max"] = numbers(hi, "an accessor maximum");
    }
    return s.append("accessors", std::move(a));
}

int writeIndexAccessor(State& s, const std::vector<std::uint32_t>& indices) {
    const std::uint32_t largest = indices.empty() ? 0 : *std::max_element(indices.begin(), indices.end());
    int view = 0, type = 0;
    if (largest < 65535) { // 65535 is primitive restart in some APIs: the validator refuses it
        std::vector<std::uint16_t> narrow(indices.begin(), indices.end());
        view = addView(s, narrow.data(), narrow.size() * 2, 34963);
        type = 5123;
    } else {
        view = addView(s, indices.data(), indices.size() * 4, 34963);
        type = 5125;
    }
    return s.append("accessors",
                    {{"bufferView", view}, {"componentType", type}, {"count", indices.size()}, {"type", "SCALAR"}});
}

int writeBufferView(State& s, std::span<const std::uint8_t> bytes) {
    return addView(s, bytes.data(), bytes.size(), 0);
}

} // namespace tessera::loaders::gltf::exporter
