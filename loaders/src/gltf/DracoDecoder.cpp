// KHR_draco_mesh_compression: draco decodes a primitive's bufferView into a mesh
// (or, for POINTS, a point cloud); the extension's `attributes` map glTF
// semantics to draco's attribute unique ids. Each decoded attribute becomes the
// data of the primitive's accessor for that semantic, the faces the data of its
// `indices` accessor, in the accessors' own componentType: the accessors are the
// contract (count, type, componentType), and anything draco decodes that breaks
// it is refused with the accessor's JSON path rather than silently converted.
//
// Bounds: the accessor counts are already ≤ ImportOptions::maxVertices
// (GltfValidate); the payload is checked to start with a draco header and to be
// a geometry the primitive can use before the (allocating) decode; the decoded
// point and face counts must then equal the accessors' before anything is copied.
#include "DracoDecoder.h"

#include "AccessorReader.h"

#include <draco/compression/decode.h>
#include <draco/compression/point_cloud/point_cloud_decoder.h>
#include <draco/mesh/mesh.h>

#include <cstring>
#include <limits>
#include <memory>
#include <type_traits>

namespace tessera::loaders::gltf {

namespace {

const char* EXT = "KHR_draco_mesh_compression";

/// The draco data type whose values are stored as glTF componentType `t`.
draco::DataType dracoType(int t) {
    switch (t) {
    case 5120: return draco::DT_INT8;
    case 5121: return draco::DT_UINT8;
    case 5122: return draco::DT_INT16;
    case 5123: return draco::DT_UINT16;
    case 5125: return draco::DT_UINT32;
    case 5126: return draco::DT_FLOAT32;
    default: return draco::DT_INVALID;
    }
}

bool isIntegral(draco::DataType t) {
    return t == draco::DT_INT8 || t == draco::DT_UINT8 || t == draco::DT_INT16 || t == draco::DT_UINT16 ||
           t == draco::DT_INT32 || t == draco::DT_UINT32;
}

/// Writes the components of every point of `att` as `T` into `out` (tight).
/// draco may store integers in a wider type than the accessor's (JOINTS_0 as
/// uint8 for an UNSIGNED_SHORT accessor, …): each value must fit `T` exactly.
template <class T>
bool copyPoints(const draco::PointAttribute& att, std::size_t points, int components, std::uint8_t* out) {
    T value[4];
    for (std::size_t i = 0; i < points; ++i) {
        const draco::AttributeValueIndex v = att.mapped_index(draco::PointIndex(std::uint32_t(i)));
        if (v.value() >= att.size()) return false;
        if constexpr (std::is_integral_v<T>) {
            std::int64_t wide[4];
            if (!att.ConvertValue<std::int64_t>(v, std::int8_t(components), wide)) return false;
            for (int c = 0; c < components; ++c) {
                if (wide[c] < std::int64_t(std::numeric_limits<T>::min()) ||
                    wide[c] > std::int64_t(std::numeric_limits<T>::max()))
                    return false;
                value[c] = T(wide[c]);
            }
        } else {
            if (!att.ConvertValue<T>(v, std::int8_t(components), value)) return false;
        }
        std::memcpy(out + i * sizeof(T) * std::size_t(components), value, sizeof(T) * std::size_t(components));
    }
    return true;
}

class DracoPrimitive {
public:
    DracoPrimitive(Context& c, int m, int k, const json& e)
        : ctx(c), mesh(m), prim(k), ext(e), path(pointer("/meshes", m, "primitives", k)),
          extPath(pointer("/meshes", m, "primitives", k, "extensions", EXT)) {}

    void run() {
        const auto& p = ctx.model.meshes[std::size_t(mesh)].primitives[std::size_t(prim)];
        const int mode = p.mode < 0 ? 4 : p.mode;

        const json* view = ext.is_object() && ext.contains("bufferView") ? &ext["bufferView"] : nullptr;
        if (!view) ctx.fail(Kind::Malformed, extPath + "/bufferView", "required property is missing");
        if (!view->is_number_integer() || view->get<std::int64_t>() < 0 ||
            std::size_t(view->get<std::int64_t>()) >= ctx.model.bufferViews.size())
            ctx.fail(Kind::Malformed, extPath + "/bufferView",
                     "bufferView " + view->dump() + " does not exist (the file has " +
                         std::to_string(ctx.model.bufferViews.size()) + ")");
        const json* attrs = ext.contains("attributes") ? &ext["attributes"] : nullptr;
        if (!attrs || !attrs->is_object())
            ctx.fail(Kind::Malformed, extPath + "/attributes", "required object is missing");

        const auto bytes = bufferViewBytes(ctx, view->get<int>(), extPath + "/bufferView");
        draco::DecoderBuffer buffer;
        buffer.Init(reinterpret_cast<const char*>(bytes.data()), bytes.size());

        // The header first: it says what the payload is without decoding it.
        {
            draco::DecoderBuffer probe;
            probe.Init(reinterpret_cast<const char*>(bytes.data()), bytes.size());
            draco::DracoHeader header{};
            const draco::Status s = draco::PointCloudDecoder::DecodeHeader(&probe, &header);
            if (!s.ok()) fail("the bufferView is not a draco payload: " + s.error_msg_string());
        }
        const auto type = draco::Decoder::GetEncodedGeometryType(&buffer);
        if (!type.ok()) fail(type.status().error_msg_string());
        const bool isMesh = type.value() == draco::TRIANGULAR_MESH;
        if (!isMesh && type.value() != draco::POINT_CLOUD) fail("unknown draco geometry type");
        if (isMesh != (mode == 4))
            fail(std::string("draco ") + (isMesh ? "triangle mesh" : "point cloud") + " for a primitive of mode " +
                 std::to_string(mode) + (isMesh ? " (only TRIANGLES can be a draco mesh)"
                                                : " (a point cloud has no triangles)"));

        draco::Decoder decoder;
        std::unique_ptr<draco::PointCloud> cloud;
        if (isMesh) {
            auto r = decoder.DecodeMeshFromBuffer(&buffer);
            if (!r.ok()) fail("draco could not decode the mesh: " + r.status().error_msg_string());
            cloud = std::move(r).value();
        } else {
            auto r = decoder.DecodePointCloudFromBuffer(&buffer);
            if (!r.ok()) fail("draco could not decode the point cloud: " + r.status().error_msg_string());
            cloud = std::move(r).value();
        }
        const std::size_t points = cloud->num_points();
        if (std::int64_t(points) > ctx.options.maxVertices)
            ctx.fail(Kind::LimitExceeded, extPath,
                     "draco decoded " + std::to_string(points) + " points, more than maxVertices (" +
                         std::to_string(ctx.options.maxVertices) + ")");

        for (auto it = attrs->begin(); it != attrs->end(); ++it) attribute(*cloud, points, it.key(), it.value(), p);
        if (isMesh) faces(static_cast<const draco::Mesh&>(*cloud), points, p);
    }

private:
    Context& ctx;
    int mesh, prim;
    const json& ext;
    std::string path, extPath;

    [[noreturn]] void fail(const std::string& problem) const { ctx.fail(Kind::Malformed, extPath, problem); }

    /// The accessor's bytes, refusing an accessor that a second primitive decodes too.
    std::vector<std::uint8_t>& slot(int accessor, const std::string& usage) {
        auto [it, fresh] = ctx.decodedAccessors.try_emplace(accessor);
        if (!fresh)
            ctx.fail(Kind::Malformed, usage,
                     "accessor " + std::to_string(accessor) + " is decoded by more than one draco primitive");
        return it->second;
    }

    void attribute(const draco::PointCloud& cloud, std::size_t points, const std::string& semantic, const json& id,
                   const tinygltf::Primitive& p) {
        const std::string idPath = pointer(extPath + "/attributes", semantic);
        auto acc = p.attributes.find(semantic);
        if (acc == p.attributes.end())
            ctx.fail(Kind::Malformed, idPath, "the primitive has no " + semantic + " accessor for this attribute");
        if (!id.is_number_integer() || id.get<std::int64_t>() < 0 ||
            id.get<std::int64_t>() > std::int64_t(std::numeric_limits<std::uint32_t>::max()))
            ctx.fail(Kind::Malformed, idPath, "must be a non-negative integer");
        const draco::PointAttribute* att = cloud.GetAttributeByUniqueId(id.get<std::uint32_t>());
        if (!att) ctx.fail(Kind::Malformed, idPath, "draco attribute " + id.dump() + " is not in the payload");

        const auto& a = ctx.model.accessors[std::size_t(acc->second)];
        const std::string accPath = pointer("/accessors", acc->second);
        const int components = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type));
        if (a.count != points)
            ctx.fail(Kind::Malformed, accPath + "/count",
                     "count " + std::to_string(a.count) + " does not match the " + std::to_string(points) +
                         " points draco decoded for " + semantic);
        if (components != att->num_components())
            ctx.fail(Kind::Malformed, accPath + "/type",
                     "the accessor has " + std::to_string(components) + " components, draco decoded " +
                         std::to_string(int(att->num_components())) + " for " + semantic);
        // Floats stay floats and integers integers: a quantised float attribute is
        // dequantised by draco already, so any other pairing is a broken file.
        const draco::DataType want = dracoType(a.componentType);
        const bool compatible = want == att->data_type() ||
                                (want != draco::DT_FLOAT32 && want != draco::DT_INVALID && isIntegral(att->data_type()));
        if (!compatible)
            ctx.fail(Kind::Malformed, accPath + "/componentType",
                     "componentType " + std::to_string(a.componentType) + " does not match the draco data of " +
                         semantic);
        if (components < 1 || components > 4)
            ctx.fail(Kind::Malformed, accPath + "/type", "draco attributes have 1 to 4 components");

        const std::size_t size = a.componentType == 5126 || a.componentType == 5125 ? 4
                                 : a.componentType == 5122 || a.componentType == 5123 ? 2 : 1;
        std::vector<std::uint8_t>& out = slot(acc->second, idPath);
        out.assign(points * std::size_t(components) * size, 0);
        bool ok = false;
        switch (a.componentType) {
        case 5120: ok = copyPoints<std::int8_t>(*att, points, components, out.data()); break;
        case 5121: ok = copyPoints<std::uint8_t>(*att, points, components, out.data()); break;
        case 5122: ok = copyPoints<std::int16_t>(*att, points, components, out.data()); break;
        case 5123: ok = copyPoints<std::uint16_t>(*att, points, components, out.data()); break;
        case 5125: ok = copyPoints<std::uint32_t>(*att, points, components, out.data()); break;
        default: ok = copyPoints<float>(*att, points, components, out.data()); break;
        }
        if (!ok)
            ctx.fail(Kind::Malformed, accPath + "/componentType",
                     "draco's " + semantic + " values do not fit componentType " + std::to_string(a.componentType));
    }

    void faces(const draco::Mesh& m, std::size_t points, const tinygltf::Primitive& p) {
        if (p.indices < 0) ctx.fail(Kind::Malformed, path + "/indices", "a draco mesh needs an indices accessor");
        const auto& a = ctx.model.accessors[std::size_t(p.indices)];
        const std::string accPath = pointer("/accessors", p.indices);
        const std::size_t corners = std::size_t(m.num_faces()) * 3;
        if (a.count != corners)
            ctx.fail(Kind::Malformed, accPath + "/count",
                     "count " + std::to_string(a.count) + " does not match the " + std::to_string(corners) +
                         " indices of the " + std::to_string(m.num_faces()) + " faces draco decoded");
        const std::uint64_t limit = a.componentType == 5121 ? 0xFFull : a.componentType == 5123 ? 0xFFFFull : 0xFFFFFFFFull;
        const std::size_t size = a.componentType == 5121 ? 1 : a.componentType == 5123 ? 2 : 4;
        std::vector<std::uint8_t>& out = slot(p.indices, path + "/indices");
        out.assign(corners * size, 0);
        for (std::size_t f = 0; f < m.num_faces(); ++f) {
            const draco::Mesh::Face& face = m.face(draco::FaceIndex(std::uint32_t(f)));
            for (std::size_t c = 0; c < 3; ++c) {
                const std::uint32_t v = face[c].value();
                if (v >= points || v > limit)
                    ctx.fail(Kind::Malformed, accPath,
                             "draco face " + std::to_string(f) + " has index " + std::to_string(v) +
                                 ", out of range for " + std::to_string(points) + " points or componentType " +
                                 std::to_string(a.componentType));
                std::memcpy(out.data() + (3 * f + c) * size, &v, size); // little-endian: the low bytes
            }
        }
    }
};

} // namespace

void decodeDracoPrimitives(Context& ctx) {
    const json* meshes = ctx.doc.contains("meshes") ? &ctx.doc["meshes"] : nullptr;
    if (!meshes || !meshes->is_array()) return;
    for (std::size_t m = 0; m < meshes->size() && m < ctx.model.meshes.size(); ++m) {
        const json& prims = (*meshes)[m]["primitives"];
        for (std::size_t k = 0; k < prims.size() && k < ctx.model.meshes[m].primitives.size(); ++k) {
            const json& prim = prims[k];
            if (!prim.contains("extensions") || !prim["extensions"].is_object() ||
                !prim["extensions"].contains(EXT))
                continue;
            DracoPrimitive(ctx, int(m), int(k), prim["extensions"][EXT]).run();
        }
    }
}

} // namespace tessera::loaders::gltf
