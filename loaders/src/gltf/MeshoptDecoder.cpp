// EXT_meshopt_compression: the extension object of a bufferView names the
// compressed bytes (buffer, byteOffset, byteLength) and the layout they decode
// to (count elements of byteStride bytes), decoded by meshoptimizer's decoders,
// which are safe on untrusted input (they fail, or produce garbage, but never
// read or write out of the ranges given). The rules checked are the
// extension's "for the extension object to be valid" list, with JSON paths.
#include "MeshoptDecoder.h"

#include <meshoptimizer.h>

#include <cstring>

namespace tessera::loaders::gltf {

namespace {

const char* EXT = "EXT_meshopt_compression";

const json* extensionOf(const json& o) {
    if (!o.is_object()) return nullptr;
    auto e = o.find("extensions");
    if (e == o.end() || !e->is_object()) return nullptr;
    auto x = e->find(EXT);
    return x == e->end() ? nullptr : &*x;
}

const json& arrayOf(const json& doc, const char* key) {
    static const json empty = json::array();
    auto it = doc.find(key);
    return it != doc.end() && it->is_array() ? *it : empty;
}

/// An integer member ≥ minimum (absent: `fallback`, or a failure when required).
std::int64_t integer(const Context& ctx, const json& o, const char* key, const std::string& path,
                     std::int64_t fallback, bool required, std::int64_t minimum) {
    auto it = o.find(key);
    const std::string p = pointer(path, key);
    if (it == o.end()) {
        if (required) ctx.fail(Kind::Malformed, p, "required property is missing");
        return fallback;
    }
    if (!it->is_number_integer()) ctx.fail(Kind::Malformed, p, "must be an integer");
    const std::int64_t v = it->is_number_unsigned() && it->get<std::uint64_t>() > std::uint64_t(INT64_MAX)
                               ? INT64_MAX
                               : it->get<std::int64_t>();
    if (v < minimum)
        ctx.fail(Kind::Malformed, p,
                 "value " + std::to_string(v) + " is less than the minimum " + std::to_string(minimum));
    return v;
}

std::string text(const Context& ctx, const json& o, const char* key, const std::string& path, const char* fallback) {
    auto it = o.find(key);
    if (it == o.end()) {
        if (!fallback) ctx.fail(Kind::Malformed, pointer(path, key), "required property is missing");
        return fallback;
    }
    if (!it->is_string()) ctx.fail(Kind::Malformed, pointer(path, key), "must be a string");
    return it->get<std::string>();
}

} // namespace

bool isMeshoptFallbackBuffer(const Context& ctx, std::size_t index) {
    const json& buffers = arrayOf(ctx.doc, "buffers");
    if (index >= buffers.size() || !buffers[index].is_object() || buffers[index].contains("uri")) return false;
    if (ctx.isGlb && index == 0 && ctx.hasBin) return false; // the BIN chunk
    if (const json* e = extensionOf(buffers[index]); e && e->is_object()) {
        auto f = e->find("fallback");
        if (f != e->end() && f->is_boolean() && f->get<bool>()) return true;
    }
    bool referenced = false;
    for (const json& v : arrayOf(ctx.doc, "bufferViews")) {
        if (!v.is_object()) continue;
        auto b = v.find("buffer");
        if (b == v.end() || !b->is_number_unsigned() || b->get<std::uint64_t>() != index) continue;
        if (!extensionOf(v)) return false;
        referenced = true;
    }
    return referenced;
}

void decodeMeshoptViews(Context& ctx) {
    const json& views = arrayOf(ctx.doc, "bufferViews");
    const json& buffers = arrayOf(ctx.doc, "buffers");
    for (std::size_t i = 0; i < views.size() && i < ctx.model.bufferViews.size(); ++i) {
        const std::string vp = pointer("/bufferViews", i);
        const json* e = extensionOf(views[i]);
        const std::int64_t parentBuffer = ctx.model.bufferViews[i].buffer;
        if (!e) {
            if (parentBuffer >= 0 && isMeshoptFallbackBuffer(ctx, std::size_t(parentBuffer)))
                ctx.fail(Kind::Malformed, vp + "/buffer",
                         "buffer " + std::to_string(parentBuffer) +
                             " is an EXT_meshopt_compression fallback without data, and this bufferView is not compressed");
            continue;
        }
        const std::string p = vp + "/extensions/" + EXT;
        if (!e->is_object()) ctx.fail(Kind::Malformed, p, "must be an object");
        const std::int64_t buffer = integer(ctx, *e, "buffer", p, 0, true, 0);
        if (std::size_t(buffer) >= ctx.model.buffers.size())
            ctx.fail(Kind::Malformed, p + "/buffer",
                     "buffer " + std::to_string(buffer) + " does not exist (the file has " +
                         std::to_string(ctx.model.buffers.size()) + ")");
        const json* be = std::size_t(buffer) < buffers.size() ? extensionOf(buffers[std::size_t(buffer)]) : nullptr;
        const bool markedFallback = be && be->is_object() && be->contains("fallback") &&
                                    (*be)["fallback"].is_boolean() && (*be)["fallback"].get<bool>();
        if (isMeshoptFallbackBuffer(ctx, std::size_t(buffer)) || markedFallback)
            ctx.fail(Kind::Malformed, p + "/buffer",
                     "buffer " + std::to_string(buffer) + " is a fallback buffer, not compressed data");
        const std::int64_t offset = integer(ctx, *e, "byteOffset", p, 0, false, 0);
        const std::int64_t length = integer(ctx, *e, "byteLength", p, 0, true, 1);
        const std::int64_t stride = integer(ctx, *e, "byteStride", p, 0, true, 1);
        const std::int64_t count = integer(ctx, *e, "count", p, 0, true, 1);
        const std::string mode = text(ctx, *e, "mode", p, nullptr);
        const std::string filter = text(ctx, *e, "filter", p, "NONE");

        const bool attributes = mode == "ATTRIBUTES";
        if (!attributes && mode != "TRIANGLES" && mode != "INDICES")
            ctx.fail(Kind::Malformed, p + "/mode", "invalid mode '" + mode + "'");
        if (filter != "NONE" && filter != "OCTAHEDRAL" && filter != "QUATERNION" && filter != "EXPONENTIAL")
            ctx.fail(Kind::Malformed, p + "/filter", "invalid filter '" + filter + "'");
        if (attributes && (stride % 4 != 0 || stride > 256))
            ctx.fail(Kind::Malformed, p + "/byteStride",
                     "byteStride " + std::to_string(stride) + " of ATTRIBUTES is not a multiple of 4 up to 256");
        if (!attributes && stride != 2 && stride != 4)
            ctx.fail(Kind::Malformed, p + "/byteStride",
                     "byteStride " + std::to_string(stride) + " of " + mode + " is not 2 or 4");
        if (mode == "TRIANGLES" && count % 3 != 0)
            ctx.fail(Kind::Malformed, p + "/count", "count " + std::to_string(count) + " of TRIANGLES is not a multiple of 3");
        if (!attributes && filter != "NONE")
            ctx.fail(Kind::Malformed, p + "/filter", "filter '" + filter + "' is only allowed for ATTRIBUTES");
        if ((filter == "OCTAHEDRAL" && stride != 4 && stride != 8) || (filter == "QUATERNION" && stride != 8) ||
            (filter == "EXPONENTIAL" && stride % 4 != 0))
            ctx.fail(Kind::Malformed, p + "/byteStride",
                     "byteStride " + std::to_string(stride) + " is not allowed with filter '" + filter + "'");
        const auto& bv = ctx.model.bufferViews[i];
        if (bv.byteStride != 0 && std::int64_t(bv.byteStride) != stride)
            ctx.fail(Kind::Malformed, p + "/byteStride",
                     "byteStride " + std::to_string(stride) + " differs from the bufferView's " +
                         std::to_string(bv.byteStride));

        // Limits before the allocation: count × byteStride (stride ≤ 256) is the size.
        if (count > ctx.options.maxVertices)
            ctx.fail(Kind::LimitExceeded, p + "/count",
                     "count " + std::to_string(count) + " exceeds maxVertices (" +
                         std::to_string(ctx.options.maxVertices) + ")");
        const std::int64_t size = count * stride;
        if (size != std::int64_t(bv.byteLength))
            ctx.fail(Kind::Malformed, p + "/count",
                     "count × byteStride = " + std::to_string(size) + " differs from the bufferView's byteLength " +
                         std::to_string(bv.byteLength));
        if (size > ctx.options.maxFileBytes)
            ctx.fail(Kind::LimitExceeded, p + "/count",
                     "the view decodes to " + std::to_string(size) + " bytes, more than maxFileBytes (" +
                         std::to_string(ctx.options.maxFileBytes) + ")");
        ctx.countBytes(size, p);
        const auto& data = ctx.model.buffers[std::size_t(buffer)].data;
        if (offset > std::int64_t(data.size()) || length > std::int64_t(data.size()) - offset)
            ctx.fail(Kind::Malformed, p + "/byteLength",
                     "bytes [" + std::to_string(offset) + ", " + std::to_string(offset + length) +
                         ") exceed buffer " + std::to_string(buffer) + "'s " + std::to_string(data.size()) + " bytes");

        std::vector<std::uint8_t> out(static_cast<std::size_t>(size));
        const unsigned char* src = data.data() + offset;
        const std::size_t n = std::size_t(count), s = std::size_t(stride), len = std::size_t(length);
        int rc = 0;
        if (attributes) rc = meshopt_decodeVertexBuffer(out.data(), n, s, src, len);
        else if (mode == "TRIANGLES") rc = meshopt_decodeIndexBuffer(out.data(), n, s, src, len);
        else rc = meshopt_decodeIndexSequence(out.data(), n, s, src, len);
        if (rc != 0)
            ctx.fail(Kind::Malformed, p,
                     "meshoptimizer could not decode the " + mode + " data (error " + std::to_string(rc) + ")");
        if (filter == "OCTAHEDRAL") meshopt_decodeFilterOct(out.data(), n, s);
        else if (filter == "QUATERNION") meshopt_decodeFilterQuat(out.data(), n, s);
        else if (filter == "EXPONENTIAL") meshopt_decodeFilterExp(out.data(), n, s);
        ctx.decodedViews[int(i)] = std::move(out);
    }
}

} // namespace tessera::loaders::gltf
