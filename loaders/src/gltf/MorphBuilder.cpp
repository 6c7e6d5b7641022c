// MorphBuilder: see MorphBuilder.h. Validation of targets and weights, the shared
// base and targets, and the per-node MorphingMesh with its default weights.
#include "MorphBuilder.h"

#include "AccessorReader.h"
#include "JsonChecks.h"

#include <engine/VertexBuffer.h>

namespace tessera::loaders::gltf {

namespace {

void checkWeights(const Context& ctx, const json& o, const std::string& path, std::size_t targets) {
    const json* w = checks::member(o, "weights");
    if (!w) return;
    const std::string p = path + "/weights";
    if (!w->is_array()) ctx.fail(Kind::Malformed, p, "must be an array");
    if (w->size() != targets)
        ctx.fail(Kind::Malformed, p,
                 std::to_string(w->size()) + " weights for " + std::to_string(targets) + " morph targets");
    for (std::size_t i = 0; i < w->size(); ++i)
        if (!(*w)[i].is_number() || !std::isfinite((*w)[i].get<double>()))
            ctx.fail(Kind::Malformed, pointer(p, i), "must be a finite number");
}

/// A target attribute needs the same attribute in the primitive, with as many
/// elements (MESH_PRIMITIVE_MORPH_TARGET_NO_BASE_ACCESSOR, …_INVALID_ATTRIBUTE_COUNT).
void checkBase(const Context& ctx, const json& prim, const std::string& name, std::int64_t a, const std::string& ap) {
    const json* base = checks::member(prim["attributes"], name.c_str());
    if (!base) ctx.fail(Kind::Malformed, ap, "the primitive has no " + name + " attribute for this target to move");
    const std::int64_t n = checks::accessorShape(ctx, a).count, b = checks::accessorShape(ctx, base->get<std::int64_t>()).count;
    if (n != b)
        ctx.fail(Kind::Malformed, ap,
                 "accessor " + std::to_string(a) + " has " + std::to_string(n) + " elements, the primitive's " + name +
                     " has " + std::to_string(b));
}

std::size_t targetsOf(const json& mesh) {
    const json& prims = mesh["primitives"];
    return prims[0].contains("targets") ? prims[0]["targets"].size() : 0;
}

} // namespace

std::size_t morphTargetCount(const Context& ctx, int mesh) {
    return targetsOf(ctx.doc["meshes"][std::size_t(mesh)]);
}

void validateMorphTargets(Context& ctx) {
    const json& meshes = checks::root(ctx, "meshes");
    const std::size_t accessors = checks::root(ctx, "accessors").size();
    for (std::size_t m = 0; m < meshes.size(); ++m) {
        const std::string mp = pointer("/meshes", m);
        const json& prims = meshes[m]["primitives"]; // GltfValidate: a non-empty array of objects
        const std::size_t count = targetsOf(meshes[m]);
        for (std::size_t k = 0; k < prims.size(); ++k) {
            const std::string p = pointer(mp, "primitives", k);
            const json* targets = checks::objects(ctx, prims[k], "targets", p, false);
            const std::size_t n = targets ? targets->size() : 0;
            if (n != count)
                ctx.fail(Kind::Malformed, p + "/targets",
                         std::to_string(n) + " morph targets, primitive 0 of the mesh has " + std::to_string(count));
            for (std::size_t t = 0; t < n; ++t)
                for (auto it = (*targets)[t].begin(); it != (*targets)[t].end(); ++it) {
                    const std::string ap = pointer(p, "targets", t, it.key());
                    const std::int64_t a = checks::index(ctx, it.value(), ap, accessors, "accessor");
                    checkBase(ctx, prims[k], it.key(), a, ap);
                    if (it.key() != "POSITION" && it.key() != "NORMAL") continue;
                    const auto s = checks::accessorShape(ctx, a);
                    const bool ok = s.type == "VEC3" &&
                                    (s.componentType == 5126 ||
                                     ((s.componentType == 5120 || s.componentType == 5122) && s.normalized) ||
                                     (it.key() == "POSITION" && !s.normalized &&
                                      (s.componentType == 5120 || s.componentType == 5122)));
                    if (!ok)
                        ctx.fail(Kind::Malformed, ap,
                                 "accessor " + std::to_string(a) + " has a type or componentType " + it.key() +
                                     " targets do not allow");
                }
        }
        checkWeights(ctx, meshes[m], mp, count);
    }
    const json& nodes = checks::root(ctx, "nodes");
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        if (!nodes[i].contains("weights")) continue;
        const std::string p = pointer("/nodes", i);
        if (!nodes[i].contains("mesh")) ctx.fail(Kind::Malformed, p + "/weights", "weights on a node without a mesh");
        checkWeights(ctx, nodes[i], p, targetsOf(meshes[nodes[i]["mesh"].get<std::size_t>()]));
    }
}

bool MorphBuilder::hasTargets(int mesh, int k) const {
    return !ctx_.model.meshes[std::size_t(mesh)].primitives[std::size_t(k)].targets.empty();
}

MorphBuilder::Shared& MorphBuilder::shared(int mesh, int k, const Ref<VertexBuffer>& source, std::size_t sourceCount,
                                           const std::vector<std::uint32_t>& corners) {
    const auto key = std::make_pair(mesh, k);
    if (auto it = shared_.find(key); it != shared_.end()) return it->second;
    const auto& prim = ctx_.model.meshes[std::size_t(mesh)].primitives[std::size_t(k)];
    const std::string path = pointer("/meshes", mesh, "primitives", k, "targets");
    const int n = source->getVertexCount();

    // The base with float positions and normals (decoded, scale and bias applied).
    Shared out;
    out.base = tessera::duplicate(*source);
    const float scale = source->getPositionScale();
    const glm::vec3 bias = source->getPositionBias();
    std::vector<float> basePositions = source->getPositions()->toFloats();
    for (std::size_t i = 0; i < basePositions.size(); ++i) basePositions[i] = basePositions[i] * scale + bias[int(i % 3)];
    const std::vector<float> baseNormals = source->getNormals()->toFloats(); // SceneBuilder always sets normals
    auto floats = [n](const std::vector<float>& v) {
        auto a = std::make_shared<VertexArray>(n, 3, VertexArray::FLOAT);
        a->set(0, n, std::span<const float>(v));
        return a;
    };
    out.base->setPositions(floats(basePositions));
    const Ref<VertexArray> normalArray = floats(baseNormals);
    out.base->setNormals(normalArray);

    for (std::size_t t = 0; t < prim.targets.size(); ++t) {
        auto target = tessera::duplicate(*out.base); // shares the colour and texture coordinate arrays
        for (const char* semantic : {"POSITION", "NORMAL"}) {
            auto it = prim.targets[t].find(semantic);
            if (it == prim.targets[t].end()) continue;
            const std::string ap = pointer(path, t, semantic);
            const AccessorData d = readAccessor(ctx_, it->second);
            if (d.count != sourceCount)
                ctx_.fail(Kind::Malformed, ap,
                          "accessor " + std::to_string(d.index) + " has " + std::to_string(d.count) +
                              " elements, POSITION has " + std::to_string(sourceCount));
            const bool position = semantic[0] == 'P';
            // Without NORMAL the base's normals are flat ones: there is nothing to displace.
            if (!position && !prim.attributes.count("NORMAL")) continue;
            std::vector<float> v = position ? basePositions : baseNormals;
            for (std::size_t i = 0; i < std::size_t(n); ++i) {
                const std::size_t from = corners.empty() ? i : std::size_t(corners[i]);
                for (int c = 0; c < 3; ++c) v[i * 3 + std::size_t(c)] += d.get(from, c);
            }
            if (position) target->setPositions(floats(v));
            else target->setNormals(floats(v));
        }
        out.targets.push_back(target);
    }
    return shared_.emplace(key, std::move(out)).first->second;
}

Ref<MorphingMesh> MorphBuilder::build(int node, int k, const Ref<VertexBuffer>& base, const Ref<IndexBuffer>& indices,
                                      const Ref<Appearance>& appearance, std::size_t sourceCount,
                                      const std::vector<std::uint32_t>& corners) {
    const auto& n = ctx_.model.nodes[std::size_t(node)];
    Shared& s = shared(n.mesh, k, base, sourceCount, corners);
    auto mesh = std::make_shared<MorphingMesh>(s.base, s.targets, std::vector<Ref<IndexBuffer>>{indices},
                                               std::vector<Ref<Appearance>>{appearance});
    const auto& defaults = !n.weights.empty() ? n.weights : ctx_.model.meshes[std::size_t(n.mesh)].weights;
    std::vector<float> w(s.targets.size(), 0.0f);
    for (std::size_t i = 0; i < w.size() && i < defaults.size(); ++i) w[i] = float(defaults[i]);
    mesh->setWeights(w);
    objects_.morphs[std::size_t(node)].push_back(mesh.get());
    return mesh;
}

} // namespace tessera::loaders::gltf
