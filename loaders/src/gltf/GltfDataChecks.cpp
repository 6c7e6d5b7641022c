// Data checks: what the accessors' bytes must satisfy, checked once tinygltf has
// loaded the buffers and before the builder uses them. GltfValidate checks the
// JSON and that every byte range exists; these check the values in those ranges,
// each refusal at the JSON path the Khronos glTF-Validator reports for it:
//
//   ACCESSOR_INVALID_FLOAT          NaN or ±Inf in a FLOAT accessor       /accessors/i
//   ACCESSOR_MIN/MAX_MISMATCH,      declared min/max ≠ the data's         /accessors/i/min/c
//   ACCESSOR_ELEMENT_OUT_OF_*_BOUND (compared per component, raw values)  /accessors/i/max/c
//   MESH_PRIMITIVE_UNEQUAL_ACCESSOR_COUNT  attribute counts differ        …/attributes/NAME
//   ACCESSOR_VECTOR3_NON_UNIT       NORMAL not of unit length             …/attributes/NORMAL
//   ACCESSOR_NON_CLAMPED            a FLOAT COLOR_n outside [0, 1]         …/attributes/COLOR_n
//   ACCESSOR_INDEX_PRIMITIVE_RESTART 255 / 65535 / 2³²−1 as an index      …/primitives/k/indices
//   ACCESSOR_INDEX_OOB              index ≥ the vertex count (all modes)  …/primitives/k/indices
//
// Tolerances are the validator's, so any file it passes passes here too.
#include "AccessorReader.h"
#include "GltfContext.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <sstream>

namespace tessera::loaders::gltf {

namespace {

/// |length − 1| above this is not a unit vector (glTF-Validator's unitLengthThresholdVec3).
constexpr double UNIT_LENGTH_TOLERANCE = 0.00674;

std::string number(double v) {
    std::ostringstream s;
    s.precision(9);
    s << v;
    return s.str();
}

class DataChecker {
public:
    explicit DataChecker(Context& c) : ctx(c) {}

    void run() {
        for (std::size_t i = 0; i < ctx.model.accessors.size(); ++i) accessor(int(i));
        for (std::size_t m = 0; m < ctx.model.meshes.size(); ++m)
            for (std::size_t k = 0; k < ctx.model.meshes[m].primitives.size(); ++k) primitive(int(m), int(k));
    }

private:
    Context& ctx;
    std::map<int, AccessorData> cache;

    const AccessorData& data(int index) {
        auto it = cache.find(index);
        if (it == cache.end()) it = cache.emplace(index, readAccessor(ctx, index)).first;
        return it->second;
    }

    /// Component c of element i as stored (integers not normalized): what min/max describe.
    static double raw(const AccessorData& a, std::size_t i, int c) {
        const std::size_t at = (i * std::size_t(a.components) + std::size_t(c)) * std::size_t(a.componentSize());
        const std::uint8_t* p = a.bytes.data() + at;
        switch (a.componentType) {
        case 5120: return double(static_cast<std::int8_t>(*p));
        case 5121: return double(*p);
        case 5122: {
            std::int16_t v;
            std::memcpy(&v, p, 2);
            return v;
        }
        case 5123: {
            std::uint16_t v;
            std::memcpy(&v, p, 2);
            return v;
        }
        case 5125: {
            std::uint32_t v;
            std::memcpy(&v, p, 4);
            return v;
        }
        default: {
            float v;
            std::memcpy(&v, p, 4);
            return v;
        }
        }
    }

    /// An accessor with neither bufferView nor sparse is all zeros, a placeholder
    /// (an extension may supply its data): the validator checks none of its values.
    bool hasData(int index) const {
        const auto& acc = ctx.model.accessors[std::size_t(index)];
        return acc.bufferView >= 0 || acc.sparse.isSparse;
    }

    void accessor(int index) {
        if (!hasData(index)) return;
        const auto& acc = ctx.model.accessors[std::size_t(index)];
        const std::string path = pointer("/accessors", index);
        const AccessorData& a = data(index);
        const std::size_t n = a.count;
        const int nc = a.components;
        if (a.componentType == 5126) {
            for (std::size_t i = 0; i < n; ++i)
                for (int c = 0; c < nc; ++c) {
                    const double v = raw(a, i, c);
                    if (!std::isfinite(v))
                        ctx.fail(Kind::Malformed, path,
                                 "element " + std::to_string(i) + " component " + std::to_string(c) + " is " +
                                     (std::isnan(v) ? "NaN" : v > 0 ? "Infinity" : "-Infinity"));
                }
        }
        bounds(a, acc.minValues, "min", path);
        bounds(a, acc.maxValues, "max", path);
    }

    /// The declared `min` or `max` must be exactly the data's, component by component.
    /// FLOAT values compare as the 32-bit floats the data holds (the JSON's decimal is
    /// rounded to float first), integers as the stored integers.
    void bounds(const AccessorData& a, const std::vector<double>& declared, const char* key,
                const std::string& path) {
        if (declared.empty()) return;
        const bool isMin = key[1] == 'i';
        if (declared.size() != std::size_t(a.components))
            ctx.fail(Kind::Malformed, pointer(path, key),
                     "has " + std::to_string(declared.size()) + " values, the accessor's type has " +
                         std::to_string(a.components) + " components");
        for (int c = 0; c < a.components; ++c) {
            double actual = raw(a, 0, c);
            for (std::size_t i = 1; i < a.count; ++i)
                actual = isMin ? std::min(actual, raw(a, i, c)) : std::max(actual, raw(a, i, c));
            double want = declared[std::size_t(c)];
            if (a.componentType == 5126) want = double(float(want));
            if (want != actual)
                ctx.fail(Kind::Malformed, pointer(path, key, c),
                         std::string("declared ") + (isMin ? "minimum " : "maximum ") +
                             number(declared[std::size_t(c)]) + " does not match the data's " + number(actual));
        }
    }

    void primitive(int m, int k) {
        const auto& prim = ctx.model.meshes[std::size_t(m)].primitives[std::size_t(k)];
        const std::string path = pointer("/meshes", m, "primitives", k);
        // Every attribute has the count of the first (POSITION when present).
        std::size_t vertexCount = 0;
        std::string first;
        auto pos = prim.attributes.find("POSITION");
        if (pos != prim.attributes.end()) {
            vertexCount = ctx.model.accessors[std::size_t(pos->second)].count;
            first = "POSITION";
        }
        for (const auto& [semantic, index] : prim.attributes) {
            const std::size_t count = ctx.model.accessors[std::size_t(index)].count;
            if (first.empty()) {
                vertexCount = count;
                first = semantic;
            } else if (count != vertexCount) {
                ctx.fail(Kind::Malformed, pointer(path + "/attributes", semantic),
                         "accessor " + std::to_string(index) + " has " + std::to_string(count) + " elements, " +
                             first + " has " + std::to_string(vertexCount));
            }
        }
        if (auto normal = prim.attributes.find("NORMAL"); normal != prim.attributes.end())
            unitVectors(normal->second, pointer(path + "/attributes", "NORMAL"));
        for (const auto& [semantic, index] : prim.attributes)
            if (semantic.rfind("COLOR_", 0) == 0) clamped(index, pointer(path + "/attributes", semantic));
        if (prim.indices >= 0 && !first.empty()) indices(prim.indices, vertexCount, path + "/indices");
    }

    void unitVectors(int index, const std::string& path) {
        if (!hasData(index)) return;
        const AccessorData& a = data(index);
        if (a.components != 3) return; // a wrong type is SceneBuilder's error to report
        for (std::size_t i = 0; i < a.count; ++i) {
            const double x = a.get(i, 0), y = a.get(i, 1), z = a.get(i, 2);
            const double length = std::sqrt(x * x + y * y + z * z);
            if (!(std::fabs(length - 1.0) <= UNIT_LENGTH_TOLERANCE))
                ctx.fail(Kind::Malformed, path,
                         "accessor " + std::to_string(index) + ": element " + std::to_string(i) +
                             " is not a unit vector (length " + number(length) + ")");
        }
    }

    void clamped(int index, const std::string& path) {
        if (!hasData(index) || ctx.model.accessors[std::size_t(index)].componentType != 5126) return;
        const AccessorData& a = data(index);
        for (std::size_t i = 0; i < a.count; ++i)
            for (int c = 0; c < a.components; ++c) {
                const float v = a.get(i, c);
                if (!(v >= 0.0f && v <= 1.0f))
                    ctx.fail(Kind::Malformed, path,
                             "accessor " + std::to_string(index) + ": element " + std::to_string(i) +
                                 " component " + std::to_string(c) + " is " + number(v) + ", outside [0, 1]");
            }
    }

    void indices(int index, std::size_t vertexCount, const std::string& path) {
        if (!hasData(index)) return;
        const AccessorData& a = data(index);
        if (a.components != 1) return; // GltfValidate has refused other types
        const std::uint32_t restart = a.componentType == 5121   ? 0xFFu
                                      : a.componentType == 5123 ? 0xFFFFu
                                                                : 0xFFFFFFFFu;
        for (std::size_t i = 0; i < a.count; ++i) {
            const std::uint32_t v = a.getUnsigned(i);
            if (v == restart)
                ctx.fail(Kind::Malformed, path,
                         "accessor " + std::to_string(index) + ": element " + std::to_string(i) +
                             " is the primitive restart value " + std::to_string(v) +
                             ", which glTF does not allow");
            if (v >= vertexCount)
                ctx.fail(Kind::Malformed, path,
                         "accessor " + std::to_string(index) + ": index " + std::to_string(v) + " (element " +
                             std::to_string(i) + ") is out of range for " + std::to_string(vertexCount) +
                             " vertices");
        }
    }
};

} // namespace

void checkData(Context& ctx) { DataChecker(ctx).run(); }

} // namespace tessera::loaders::gltf
