// GltfTestFile: a small glTF 2.0 file written by a test — JSON with one buffer
// as a base64 data URI, accessors appended one call each — so the skin, morph
// and animation tests state their input next to the expected values.
#pragma once

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace loaders_test {

class GltfTestFile {
public:
    nlohmann::json doc;

    GltfTestFile() { doc["asset"] = {{"version", "2.0"}}; }

    /// A FLOAT accessor of `type` ("SCALAR", "VEC3", "MAT4"…) over `values`.
    /// It carries the data's own min and max, which glTF requires of animation
    /// inputs and POSITION (and the importer checks wherever they are given).
    int floats(const std::vector<float>& values, const char* type) {
        const int a = add(values.data(), values.size() * 4, 5126, type, values.size() / components(type), false);
        const std::size_t n = std::size_t(components(type));
        if (values.size() >= n && n > 0) {
            std::vector<float> lo(values.begin(), values.begin() + std::ptrdiff_t(n)), hi = lo;
            for (std::size_t i = 0; i < values.size(); ++i) {
                lo[i % n] = std::min(lo[i % n], values[i]);
                hi[i % n] = std::max(hi[i % n], values[i]);
            }
            doc["accessors"][std::size_t(a)]["min"] = lo;
            doc["accessors"][std::size_t(a)]["max"] = hi;
        }
        return a;
    }
    /// An UNSIGNED_BYTE (bits 8) or UNSIGNED_SHORT (16) accessor, normalized or not.
    int unsignedInts(const std::vector<unsigned>& values, const char* type, int bits, bool normalized = false) {
        std::vector<std::uint8_t> raw;
        for (unsigned v : values) {
            raw.push_back(std::uint8_t(v & 0xFF));
            if (bits == 16) raw.push_back(std::uint8_t(v >> 8));
        }
        return add(raw.data(), raw.size(), bits == 8 ? 5121 : 5123, type, values.size() / components(type),
                   normalized);
    }
    /// A sparse FLOAT accessor of `count` elements, zero except elements `indices` (UNSIGNED_SHORT).
    int sparseFloats(std::size_t count, const char* type, const std::vector<unsigned>& indices,
                     const std::vector<float>& values) {
        std::vector<std::uint8_t> raw;
        for (unsigned i : indices) {
            raw.push_back(std::uint8_t(i & 0xFF));
            raw.push_back(std::uint8_t(i >> 8));
        }
        const int iv = view(raw.data(), raw.size());
        const int vv = view(values.data(), values.size() * 4);
        nlohmann::json a = {{"componentType", 5126}, {"type", type}, {"count", count}};
        a["sparse"] = {{"count", indices.size()},
                       {"indices", {{"bufferView", iv}, {"componentType", 5123}}},
                       {"values", {{"bufferView", vv}}}};
        doc["accessors"].push_back(a);
        return int(doc["accessors"].size()) - 1;
    }

    /// Writes the file into the test output folder and returns its path.
    std::filesystem::path write(const std::string& name) {
        if (!bin.empty())
            doc["buffers"] = nlohmann::json::array(
                {{{"byteLength", bin.size()}, {"uri", "data:application/octet-stream;base64," + base64(bin)}}});
        std::filesystem::create_directories(TESSERA_LOADERS_TEST_OUTPUT);
        const auto path = std::filesystem::path(TESSERA_LOADERS_TEST_OUTPUT) / name;
        std::ofstream(path) << doc.dump(1);
        return path;
    }

private:
    std::vector<std::uint8_t> bin;

    static std::size_t components(const std::string& type) {
        if (type == "SCALAR") return 1;
        if (type == "VEC2") return 2;
        if (type == "VEC3") return 3;
        if (type == "VEC4") return 4;
        return 16; // MAT4
    }
    int view(const void* data, std::size_t bytes) {
        while (bin.size() % 4) bin.push_back(0);
        const std::size_t offset = bin.size();
        bin.resize(offset + bytes);
        std::memcpy(bin.data() + offset, data, bytes);
        doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}});
        return int(doc["bufferViews"].size()) - 1;
    }
    int add(const void* data, std::size_t bytes, int componentType, const char* type, std::size_t count,
            bool normalized) {
        const int v = view(data, bytes);
        nlohmann::json a = {{"bufferView", v}, {"componentType", componentType}, {"type", type}, {"count", count}};
        if (normalized) a["normalized"] = true;
        doc["accessors"].push_back(a);
        return int(doc["accessors"].size()) - 1;
    }
    static std::string base64(const std::vector<std::uint8_t>& in) {
        static const char* abc = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
        std::string out;
        for (std::size_t i = 0; i < in.size(); i += 3) {
            const unsigned n = unsigned(in[i]) << 16 | (i + 1 < in.size() ? unsigned(in[i + 1]) << 8 : 0u) |
                               (i + 2 < in.size() ? unsigned(in[i + 2]) : 0u);
            out += abc[(n >> 18) & 63];
            out += abc[(n >> 12) & 63];
            out += i + 1 < in.size() ? abc[(n >> 6) & 63] : '=';
            out += i + 2 < in.size() ? abc[n & 63] : '=';
        }
        return out;
    }
};

} // namespace loaders_test
