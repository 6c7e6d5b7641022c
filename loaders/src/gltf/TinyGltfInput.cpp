// The rewritten copy tinygltf parses (see TinyGltfInput.h).
#include "TinyGltfInput.h"

#include "MeshoptDecoder.h"

namespace tessera::loaders::gltf {

namespace {

void appendU32(std::vector<std::uint8_t>& out, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(std::uint8_t(v >> (8 * i)));
}

/// `indices` of mesh m's primitive k when its accessor has no bufferView, else -1.
std::int64_t viewlessIndices(const json& doc, const json& prim) {
    if (!prim.is_object() || !prim.contains("indices") || !prim["indices"].is_number_integer()) return -1;
    const std::int64_t a = prim["indices"].get<std::int64_t>();
    const json& accessors = doc["accessors"];
    if (a < 0 || std::size_t(a) >= accessors.size()) return -1;
    return accessors[std::size_t(a)].contains("bufferView") ? -1 : a;
}

/// Replaces ctx.bytes by `doc`: the JSON text, or a GLB with the original BIN chunk.
void replaceBytes(Context& ctx, const json& doc) {
    std::string text = doc.dump();
    if (!ctx.isGlb) {
        ctx.bytes.assign(text.begin(), text.end());
        return;
    }
    // Header, the JSON chunk (space-padded to 4 bytes), the BIN chunk (zero-padded).
    while (text.size() % 4 != 0) text += ' ';
    const std::size_t binPadded = ctx.hasBin ? (ctx.binSize + 3) / 4 * 4 : 0;
    const std::size_t total = 12 + 8 + text.size() + (ctx.hasBin ? 8 + binPadded : 0);
    if (total >= (std::size_t(1) << 32)) ctx.fail(Kind::LimitExceeded, "", "the GLB is too large to rewrite");
    std::vector<std::uint8_t> glb;
    glb.reserve(total);
    appendU32(glb, 0x46546C67); // "glTF"
    appendU32(glb, 2);
    appendU32(glb, std::uint32_t(total));
    appendU32(glb, std::uint32_t(text.size()));
    appendU32(glb, 0x4E4F534A); // "JSON"
    glb.insert(glb.end(), text.begin(), text.end());
    if (ctx.hasBin) {
        appendU32(glb, std::uint32_t(binPadded));
        appendU32(glb, 0x004E4942); // "BIN\0"
        const auto* bin = ctx.bytes.data() + ctx.binOffset;
        glb.insert(glb.end(), bin, bin + ctx.binSize);
        glb.resize(total, 0);
        ctx.binOffset = 12 + 8 + text.size() + 8;
        ctx.binSize = binPadded;
    }
    ctx.bytes = std::move(glb);
    ctx.jsonOffset = 20;
    ctx.jsonSize = text.size();
}

} // namespace

void rewriteForTinyGltf(Context& ctx) {
    std::optional<json> copy;
    auto edit = [&]() -> json& {
        if (!copy) copy = ctx.doc;
        return *copy;
    };
    if (ctx.doc.contains("buffers"))
        for (std::size_t i = 0; i < ctx.doc["buffers"].size(); ++i)
            if (isMeshoptFallbackBuffer(ctx, i)) {
                edit()["buffers"][i]["uri"] = "data:application/octet-stream;base64,AA==";
                edit()["buffers"][i]["byteLength"] = 1;
            }
    if (ctx.doc.contains("meshes"))
        for (std::size_t m = 0; m < ctx.doc["meshes"].size(); ++m) {
            const json& prims = ctx.doc["meshes"][m]["primitives"];
            for (std::size_t k = 0; k < prims.size(); ++k)
                if (viewlessIndices(ctx.doc, prims[k]) >= 0) edit()["meshes"][m]["primitives"][k].erase("indices");
        }
    if (copy) replaceBytes(ctx, *copy);
}

void restoreIndices(Context& ctx) {
    if (!ctx.doc.contains("meshes")) return;
    for (std::size_t m = 0; m < ctx.doc["meshes"].size() && m < ctx.model.meshes.size(); ++m) {
        const json& prims = ctx.doc["meshes"][m]["primitives"];
        for (std::size_t k = 0; k < prims.size() && k < ctx.model.meshes[m].primitives.size(); ++k)
            if (const std::int64_t a = viewlessIndices(ctx.doc, prims[k]); a >= 0)
                ctx.model.meshes[m].primitives[k].indices = int(a);
    }
}

} // namespace tessera::loaders::gltf
