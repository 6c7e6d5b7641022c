// EXT_mesh_gpu_instancing: the extension's accessors read into per-instance TRS.
// Allowed accessor types follow the extension (and KHR_mesh_quantization, which
// it names): TRANSLATION and SCALE VEC3 of FLOAT or (normalized) BYTE / SHORT,
// ROTATION VEC4 of FLOAT or normalized BYTE / SHORT; all of one count. Values
// must be finite; a rotation is normalised (quantised ones are only nearly unit).
#include "Instancing.h"

#include "AccessorReader.h"

#include <cmath>

namespace tessera::loaders::gltf {

namespace {

const char* EXT = "EXT_mesh_gpu_instancing";

} // namespace

std::optional<std::vector<Instance>> readInstances(Context& ctx, int node, std::int64_t& budget) {
    const json& n = ctx.doc["nodes"][std::size_t(node)];
    auto exts = n.find("extensions");
    if (exts == n.end() || !exts->is_object() || !exts->contains(EXT)) return std::nullopt;
    const std::string p = pointer("/nodes", node, "extensions", EXT);
    const json& e = (*exts)[EXT];
    if (!n.contains("mesh")) {
        ctx.warn(p, "the node has no mesh to instance; ignored");
        return std::nullopt;
    }
    if (!e.is_object() || !e.contains("attributes") || !e["attributes"].is_object())
        ctx.fail(Kind::Malformed, p + "/attributes", "required object is missing");
    const json& attrs = e["attributes"];

    std::optional<AccessorData> t, r, s;
    std::size_t count = 0;
    bool first = true;
    for (auto it = attrs.begin(); it != attrs.end(); ++it) {
        const std::string ap = pointer(p + "/attributes", it.key());
        const bool isT = it.key() == "TRANSLATION", isR = it.key() == "ROTATION", isS = it.key() == "SCALE";
        if (!isT && !isR && !isS) {
            ctx.warn(ap, "instance attribute '" + it.key() + "' is not supported; ignored");
            continue;
        }
        if (!it->is_number_integer() || it->get<std::int64_t>() < 0 ||
            std::size_t(it->get<std::int64_t>()) >= ctx.model.accessors.size())
            ctx.fail(Kind::Malformed, ap,
                     "accessor " + it->dump() + " does not exist (the file has " +
                         std::to_string(ctx.model.accessors.size()) + ")");
        // The count, checked against the budget before the accessor is read.
        const auto& acc = ctx.model.accessors[it->get<std::size_t>()];
        if (first) {
            count = acc.count;
            if (std::int64_t(count) > budget)
                ctx.fail(Kind::LimitExceeded, ap,
                         "accessor " + it->dump() + " has " + std::to_string(count) +
                             " instances, more than what is left of maxInstances (" + std::to_string(budget) +
                             " of " + std::to_string(ctx.options.maxInstances) + ")");
            first = false;
        } else if (acc.count != count) {
            ctx.fail(Kind::Malformed, ap,
                     "accessor " + it->dump() + " has " + std::to_string(acc.count) + " elements, the others " +
                         std::to_string(count));
        }
        AccessorData a = readAccessor(ctx, it->get<int>());
        const int ct = a.componentType;
        const bool okType = isR ? (ct == 5126 || ((ct == 5120 || ct == 5122) && a.normalized))
                                : (ct == 5126 || ct == 5120 || ct == 5122);
        if (!okType || a.components != (isR ? 4 : 3))
            ctx.fail(Kind::Malformed, ap,
                     "accessor " + it->dump() + " has a type or componentType " + it.key() + " does not allow");
        for (std::size_t i = 0; i < a.count; ++i)
            for (int c = 0; c < a.components; ++c)
                if (!std::isfinite(a.get(i, c)))
                    ctx.fail(Kind::Malformed, ap,
                             "accessor " + it->dump() + ": element " + std::to_string(i) + " is not finite");
        (isT ? t : isR ? r : s) = std::move(a);
    }
    if (first) {
        ctx.warn(p + "/attributes", "no TRANSLATION, ROTATION or SCALE; the mesh is drawn once");
        return std::nullopt;
    }
    budget -= std::int64_t(count);

    std::vector<Instance> out(count);
    for (std::size_t i = 0; i < count; ++i) {
        if (t) out[i].translation = {t->get(i, 0), t->get(i, 1), t->get(i, 2)};
        if (s) out[i].scale = {s->get(i, 0), s->get(i, 1), s->get(i, 2)};
        if (r) {
            glm::quat q(r->get(i, 3), r->get(i, 0), r->get(i, 1), r->get(i, 2)); // glTF (x, y, z, w)
            const float len = glm::length(q);
            if (!(len > 0.0f))
                ctx.fail(Kind::Malformed, pointer(p + "/attributes", "ROTATION"),
                         "accessor " + std::to_string(r->index) + ": element " + std::to_string(i) +
                             " is a zero quaternion");
            out[i].rotation = q / len;
        }
    }
    return out;
}

Ref<Group> instanceGroup(const Instance& instance, const std::string& nodeName, std::size_t i) {
    auto g = std::make_shared<Group>();
    g->setName(nodeName + " instance " + std::to_string(i));
    g->setTranslation(instance.translation);
    g->setOrientation(instance.rotation);
    g->setScale(instance.scale);
    return g;
}

} // namespace tessera::loaders::gltf
