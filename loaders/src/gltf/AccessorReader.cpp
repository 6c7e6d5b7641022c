// AccessorReader: typed, strided, normalized, bounds-checked accessor reads.
#include "AccessorReader.h"

#include <algorithm>
#include <cstring>

namespace tessera::loaders::gltf {

int AccessorData::componentSize() const noexcept {
    switch (componentType) {
    case 5120: case 5121: return 1;
    case 5122: case 5123: return 2;
    default: return 4;
    }
}

float AccessorData::get(std::size_t i, int c) const noexcept {
    const std::size_t at = (i * std::size_t(components) + std::size_t(c)) * std::size_t(componentSize());
    if (at + std::size_t(componentSize()) > bytes.size()) return 0.0f;
    const std::uint8_t* p = bytes.data() + at;
    switch (componentType) {
    case 5120: {
        std::int8_t v;
        std::memcpy(&v, p, 1);
        return normalized ? std::max(float(v) / 127.0f, -1.0f) : float(v);
    }
    case 5121: return normalized ? float(*p) / 255.0f : float(*p);
    case 5122: {
        std::int16_t v;
        std::memcpy(&v, p, 2);
        return normalized ? std::max(float(v) / 32767.0f, -1.0f) : float(v);
    }
    case 5123: {
        std::uint16_t v;
        std::memcpy(&v, p, 2);
        return normalized ? float(v) / 65535.0f : float(v);
    }
    case 5125: {
        std::uint32_t v;
        std::memcpy(&v, p, 4);
        return float(v);
    }
    default: {
        float v;
        std::memcpy(&v, p, 4);
        return v;
    }
    }
}

std::uint32_t AccessorData::getUnsigned(std::size_t i) const noexcept {
    const std::size_t at = i * std::size_t(componentSize());
    if (at + std::size_t(componentSize()) > bytes.size()) return 0;
    const std::uint8_t* p = bytes.data() + at;
    switch (componentType) {
    case 5121: return *p;
    case 5123: {
        std::uint16_t v;
        std::memcpy(&v, p, 2);
        return v;
    }
    default: {
        std::uint32_t v;
        std::memcpy(&v, p, 4);
        return v;
    }
    }
}

namespace {

int sizeOf(int componentType) {
    return componentType == 5120 || componentType == 5121 ? 1 : componentType == 5122 || componentType == 5123 ? 2 : 4;
}

/// The bytes [offset, offset + length) of bufferView `view`, checked against the data.
const std::uint8_t* viewBytes(const Context& ctx, int view, std::size_t offset, std::size_t needed,
                              const std::string& path) {
    const auto& m = ctx.model;
    if (view < 0 || std::size_t(view) >= m.bufferViews.size())
        ctx.fail(Kind::Malformed, path, "bufferView " + std::to_string(view) + " does not exist");
    const auto& bv = m.bufferViews[std::size_t(view)];
    if (auto it = ctx.decodedViews.find(view); it != ctx.decodedViews.end()) {
        // EXT_meshopt_compression: the decoded bytes stand for the whole view.
        if (offset > it->second.size() || needed > it->second.size() - offset)
            ctx.fail(Kind::Malformed, path,
                     "data out of range of decoded bufferView " + std::to_string(view) + " (" +
                         std::to_string(it->second.size()) + " bytes)");
        return it->second.data() + offset;
    }
    if (bv.buffer < 0 || std::size_t(bv.buffer) >= m.buffers.size())
        ctx.fail(Kind::Malformed, path, "buffer " + std::to_string(bv.buffer) + " does not exist");
    const auto& data = m.buffers[std::size_t(bv.buffer)].data;
    if (offset > bv.byteLength || needed > bv.byteLength - offset || bv.byteOffset > data.size() ||
        bv.byteLength > data.size() - bv.byteOffset)
        ctx.fail(Kind::Malformed, path,
                 "data out of range of bufferView " + std::to_string(view) + " (" +
                     std::to_string(bv.byteLength) + " bytes)");
    return data.data() + bv.byteOffset + offset;
}

} // namespace

std::span<const std::uint8_t> bufferViewBytes(const Context& ctx, int view, const std::string& path) {
    if (view < 0 || std::size_t(view) >= ctx.model.bufferViews.size())
        ctx.fail(Kind::Malformed, path, "bufferView " + std::to_string(view) + " does not exist");
    const std::size_t length = ctx.model.bufferViews[std::size_t(view)].byteLength;
    return {viewBytes(ctx, view, 0, length, path), length};
}

AccessorData readAccessor(const Context& ctx, int index) {
    const std::string path = pointer("/accessors", index);
    if (index < 0 || std::size_t(index) >= ctx.model.accessors.size())
        ctx.fail(Kind::Malformed, path, "accessor does not exist");
    const auto& a = ctx.model.accessors[std::size_t(index)];
    AccessorData out;
    out.index = index;
    out.componentType = a.componentType;
    out.components = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type));
    out.normalized = a.normalized;
    out.count = a.count;
    if (out.components <= 0 || sizeOf(a.componentType) <= 0 || a.count == 0)
        ctx.fail(Kind::Malformed, path, "invalid type or count");
    const std::size_t element = out.elementSize();
    out.bytes.assign(out.count * element, 0); // validated: count × element ≤ the bufferView
    if (auto it = ctx.decodedAccessors.find(index); it != ctx.decodedAccessors.end()) {
        // KHR_draco_mesh_compression: DracoDecoder made exactly count × element bytes.
        std::memcpy(out.bytes.data(), it->second.data(), std::min(out.bytes.size(), it->second.size()));
    } else if (a.bufferView >= 0) {
        const auto& bv = ctx.model.bufferViews[std::size_t(a.bufferView)];
        const std::size_t stride = bv.byteStride ? bv.byteStride : element;
        const std::size_t needed = stride * (out.count - 1) + element;
        const std::uint8_t* src = viewBytes(ctx, a.bufferView, a.byteOffset, needed, path);
        if (stride == element) {
            std::memcpy(out.bytes.data(), src, out.bytes.size());
        } else {
            for (std::size_t i = 0; i < out.count; ++i)
                std::memcpy(out.bytes.data() + i * element, src + i * stride, element);
        }
    }
    if (a.sparse.isSparse) {
        const auto& s = a.sparse;
        const std::size_t n = std::size_t(s.count);
        const int ict = s.indices.componentType;
        const std::uint8_t* ind = viewBytes(ctx, s.indices.bufferView, std::size_t(s.indices.byteOffset),
                                            n * std::size_t(sizeOf(ict)), path + "/sparse/indices");
        const std::uint8_t* val = viewBytes(ctx, s.values.bufferView, std::size_t(s.values.byteOffset),
                                            n * element, path + "/sparse/values");
        for (std::size_t k = 0; k < n; ++k) {
            std::uint32_t target = 0;
            if (ict == 5121) target = ind[k];
            else if (ict == 5123) {
                std::uint16_t v;
                std::memcpy(&v, ind + 2 * k, 2);
                target = v;
            } else std::memcpy(&target, ind + 4 * k, 4);
            if (target >= out.count)
                ctx.fail(Kind::Malformed, path + "/sparse/indices",
                         "sparse index " + std::to_string(target) + " (element " + std::to_string(k) +
                             ") is out of range for count " + std::to_string(out.count));
            std::memcpy(out.bytes.data() + std::size_t(target) * element, val + k * element, element);
        }
    }
    return out;
}

std::vector<std::uint32_t> readIndices(const Context& ctx, int accessor, std::size_t vertexCount,
                                       const std::string& primitivePath) {
    const AccessorData data = readAccessor(ctx, accessor);
    std::vector<std::uint32_t> out(data.count);
    for (std::size_t i = 0; i < data.count; ++i) {
        out[i] = data.getUnsigned(i);
        if (out[i] >= vertexCount)
            ctx.fail(Kind::Malformed, primitivePath + "/indices",
                     "accessor " + std::to_string(accessor) + ": index " + std::to_string(out[i]) +
                         " (element " + std::to_string(i) + ") is out of range for " +
                         std::to_string(vertexCount) + " vertices");
    }
    return out;
}

} // namespace tessera::loaders::gltf
