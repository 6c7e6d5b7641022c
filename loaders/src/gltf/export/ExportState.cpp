// The exporter's shared helpers: exact float → JSON numbers, the preimage search
// that makes written values read back to the very same floats, and the State's
// array helpers and errors.
#include "ExportState.h"

#include <engine/Error.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <typeinfo>

namespace tessera::loaders::gltf::exporter {

json number(float f, const std::string& what) {
    if (!std::isfinite(f))
        throw tessera::Error(ErrorCode::IllegalArgument,
                             "exportGltf(): " + what + " is not finite (" + std::to_string(f) + ")");
    // The shortest decimal that round-trips as a float; read as a double it must
    // still round to f (double rounding could in principle break that).
    char buf[64];
    auto r = std::to_chars(buf, buf + sizeof buf - 1, f);
    *r.ptr = '\0';
    const double d = std::strtod(buf, nullptr);
    if (static_cast<float>(d) == f) return d;
    return static_cast<double>(f);
}

json numbers(std::span<const float> values, const std::string& what) {
    json a = json::array();
    for (float v : values) a.push_back(number(v, what));
    return a;
}

float preimage(float target, float guess, const std::function<float(float)>& f) {
    if (f(guess) == target) return guess;
    float up = guess, down = guess;
    for (int k = 0; k < 8; ++k) {
        up = std::nextafter(up, INFINITY);
        if (f(up) == target) return up;
        down = std::nextafter(down, -INFINITY);
        if (f(down) == target) return down;
    }
    return guess;
}

State::State(const std::filesystem::path& f, const ExportOptions& o) : file(f), name(f.string()), options(o) {
    omit.insert(o.omit.begin(), o.omit.end());
}

void State::fail(const std::string& what) const {
    throw tessera::Error(ErrorCode::IllegalArgument, "exportGltf(): " + name + ": " + what);
}

int State::append(const char* key, json value) {
    json& a = doc[key];
    if (!a.is_array()) a = json::array();
    a.push_back(std::move(value));
    return static_cast<int>(a.size()) - 1;
}

int State::appendUnique(const char* key, json value) {
    const std::string k = std::string(key) + ":" + value.dump(-1, ' ', false, json::error_handler_t::replace);
    if (auto it = jsonCache.find(k); it != jsonCache.end()) return it->second;
    const int index = append(key, std::move(value));
    jsonCache.emplace(k, index);
    return index;
}

std::string describe(const Object3D& object) {
    std::string type = typeid(object).name();
    // Itanium-mangled "N7tessera4MeshE" → "Mesh": the last length-prefixed name.
    std::string simple;
    for (std::size_t i = 0; i < type.size();) {
        if (std::isdigit(static_cast<unsigned char>(type[i]))) {
            std::size_t n = 0;
            while (i < type.size() && std::isdigit(static_cast<unsigned char>(type[i])))
                n = n * 10 + std::size_t(type[i++] - '0');
            simple = type.substr(i, n);
            i += n;
        } else {
            ++i;
        }
    }
    if (simple.empty()) simple = type;
    return simple + (object.getName().empty() ? std::string(" (unnamed)") : " '" + object.getName() + "'");
}

} // namespace tessera::loaders::gltf::exporter
