// KHR_node_visibility → Node::setRenderingEnable (see NodeVisibility.h).
#include "NodeVisibility.h"

namespace tessera::loaders::gltf {

namespace {

constexpr const char* NAME = "KHR_node_visibility";

const json* visibility(const json& node) {
    if (!node.is_object()) return nullptr;
    auto ext = node.find("extensions");
    if (ext == node.end() || !ext->is_object()) return nullptr;
    auto v = ext->find(NAME);
    return v == ext->end() ? nullptr : &*v;
}

} // namespace

void validateNodeVisibility(Context& ctx) {
    auto nodes = ctx.doc.find("nodes");
    if (nodes == ctx.doc.end() || !nodes->is_array()) return;
    for (std::size_t i = 0; i < nodes->size(); ++i) {
        const json* v = visibility((*nodes)[i]);
        if (!v) continue;
        const std::string p = pointer("/nodes", i, "extensions", NAME);
        if (!v->is_object()) ctx.fail(Kind::Malformed, p, "must be an object");
        for (auto it = v->begin(); it != v->end(); ++it) {
            if (it.key() == "visible") {
                if (!it->is_boolean()) ctx.fail(Kind::Malformed, p + "/visible", "must be a boolean");
            } else if (it.key() != "extras") {
                // Not our extension: an unknown property is the validator's warning
                // (UNEXPECTED_PROPERTY), not an error — only TESSERA_m3g is strict.
                ctx.warn(pointer(p, it.key()), "unknown property '" + it.key() + "' of " + NAME + "; ignored");
            }
        }
    }
}

void applyNodeVisibility(const Context& ctx, int node, Node& group) {
    const json* v = visibility(ctx.doc["nodes"][std::size_t(node)]);
    if (v && v->contains("visible") && !(*v)["visible"].get<bool>()) group.setRenderingEnable(false);
}

} // namespace tessera::loaders::gltf
