// SkinBuilder: see SkinBuilder.h. Validation of /skins, the mirror skeletons and
// the joint arrays.
#include "SkinBuilder.h"

#include "AccessorReader.h"
#include "Extras.h"
#include "JsonChecks.h"

#include <glm/gtc/type_ptr.hpp>

#include <set>

namespace tessera::loaders::gltf {

namespace {

/// Each node's parent (-1 for a root), from the validated children arrays.
std::vector<std::int64_t> parentsOf(const json& nodes) {
    std::vector<std::int64_t> parent(nodes.size(), -1);
    for (std::size_t i = 0; i < nodes.size(); ++i)
        if (const json* c = checks::member(nodes[i], "children"))
            for (const json& child : *c) parent[child.get<std::size_t>()] = std::int64_t(i);
    return parent;
}

std::int64_t rootOf(const std::vector<std::int64_t>& parent, std::int64_t n) {
    while (parent[std::size_t(n)] >= 0) n = parent[std::size_t(n)];
    return n;
}

bool isAncestorOrSelf(const std::vector<std::int64_t>& parent, std::int64_t a, std::int64_t n) {
    for (; n >= 0; n = parent[std::size_t(n)])
        if (n == a) return true;
    return false;
}

/// The skeleton must be an ancestor (or itself) of every joint (SKIN_SKELETON_INVALID);
/// a skinned node's scene must hold its joints (NODE_SKIN_NO_SCENE). Joints under
/// different roots (SKIN_NO_COMMON_ROOT) are only a warning: the mirror skeleton
/// (SkinBuilder::mirror) copies each joint's own ancestors, so no common root is
/// needed, and Khronos' Animation_Skin_06 (meant valid) has none.
void checkSkinHierarchy(Context& ctx) {
    const json& skins = checks::root(ctx, "skins");
    const json& nodes = checks::root(ctx, "nodes");
    const std::vector<std::int64_t> parent = parentsOf(nodes);
    for (std::size_t s = 0; s < skins.size(); ++s) {
        const std::string p = pointer("/skins", s);
        const json& joints = skins[s]["joints"];
        const std::int64_t root = rootOf(parent, joints[0].get<std::int64_t>());
        for (const json& j : joints)
            if (rootOf(parent, j.get<std::int64_t>()) != root) {
                ctx.warn(p + "/joints", "the joints do not have a common root");
                break;
            }
        if (const json* sk = checks::member(skins[s], "skeleton"))
            for (const json& j : joints)
                if (!isAncestorOrSelf(parent, sk->get<std::int64_t>(), j.get<std::int64_t>()))
                    ctx.fail(Kind::Malformed, p + "/skeleton",
                             "node " + sk->dump() + " is not an ancestor of joint node " + j.dump());
    }
    const json& scenes = checks::root(ctx, "scenes");
    for (std::size_t sc = 0; sc < scenes.size(); ++sc) {
        const json* roots = checks::member(scenes[sc], "nodes");
        if (!roots) continue;
        std::set<std::int64_t> inScene;
        for (const json& r : *roots) inScene.insert(r.get<std::int64_t>());
        for (std::size_t i = 0; i < nodes.size(); ++i) {
            if (!nodes[i].contains("skin") || !nodes[i].contains("mesh") ||
                !inScene.count(rootOf(parent, std::int64_t(i))))
                continue;
            for (const json& j : skins[nodes[i]["skin"].get<std::size_t>()]["joints"])
                if (!inScene.count(rootOf(parent, j.get<std::int64_t>())))
                    ctx.fail(Kind::Malformed, pointer("/nodes", i, "skin"),
                             "joint node " + j.dump() + " of the skin is not in scene " + std::to_string(sc) +
                                 ", which holds this skinned node");
        }
    }
}

/// JOINTS_n and WEIGHTS_n come in pairs (MESH_PRIMITIVE_JOINTS_WEIGHTS_MISMATCH), and a
/// node with a skin needs a mesh with joints (NODE_SKIN_WITH_NON_SKINNED_MESH).
void checkSkinnedMeshes(Context& ctx) {
    const json& meshes = checks::root(ctx, "meshes");
    for (std::size_t m = 0; m < meshes.size(); ++m)
        for (std::size_t k = 0; k < meshes[m]["primitives"].size(); ++k) {
            const json& attrs = meshes[m]["primitives"][k]["attributes"];
            std::size_t joints = 0, weights = 0;
            for (auto it = attrs.begin(); it != attrs.end(); ++it) {
                joints += it.key().rfind("JOINTS_", 0) == 0;
                weights += it.key().rfind("WEIGHTS_", 0) == 0;
            }
            if (joints != weights)
                ctx.fail(Kind::Malformed, pointer("/meshes", m, "primitives", k, "attributes"),
                         std::to_string(joints) + " JOINTS_n attributes and " + std::to_string(weights) +
                             " WEIGHTS_n: they must come in pairs");
        }
    const json& nodes = checks::root(ctx, "nodes");
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        if (!nodes[i].contains("skin") || !nodes[i].contains("mesh")) continue;
        bool skinned = false;
        for (const json& prim : meshes[nodes[i]["mesh"].get<std::size_t>()]["primitives"])
            skinned = skinned || prim["attributes"].contains("JOINTS_0");
        if (!skinned)
            ctx.fail(Kind::Malformed, pointer("/nodes", i, "skin"),
                     "the node has a skin, but its mesh " + nodes[i]["mesh"].dump() + " has no JOINTS_0");
    }
}

} // namespace

void validateSkins(Context& ctx) {
    const json& skins = checks::root(ctx, "skins");
    const std::size_t nodeCount = checks::root(ctx, "nodes").size();
    for (std::size_t s = 0; s < skins.size(); ++s) {
        const std::string p = pointer("/skins", s);
        if (!skins[s].is_object()) ctx.fail(Kind::Malformed, p, "must be an object");
        const json* joints = checks::member(skins[s], "joints");
        if (!joints) ctx.fail(Kind::Malformed, p + "/joints", "required property is missing");
        if (!joints->is_array() || joints->empty())
            ctx.fail(Kind::Malformed, p + "/joints", "must be a non-empty array");
        std::set<std::int64_t> seen;
        for (std::size_t j = 0; j < joints->size(); ++j) {
            const std::string jp = pointer(p, "joints", j);
            const std::int64_t n = checks::index(ctx, (*joints)[j], jp, nodeCount, "node");
            if (!seen.insert(n).second) ctx.fail(Kind::Malformed, jp, "node " + std::to_string(n) + " is listed twice");
        }
        checks::indexMember(ctx, skins[s], "skeleton", p, "nodes", "node", false);
        const std::int64_t ibm =
            checks::indexMember(ctx, skins[s], "inverseBindMatrices", p, "accessors", "accessor", false);
        if (ibm >= 0) {
            const auto a = checks::accessorShape(ctx, ibm);
            if (a.type != "MAT4" || a.componentType != 5126)
                ctx.fail(Kind::Malformed, p + "/inverseBindMatrices",
                         "accessor " + std::to_string(ibm) + " is not MAT4 FLOAT");
            if (std::size_t(a.count) < joints->size())
                ctx.fail(Kind::Malformed, p + "/inverseBindMatrices",
                         "accessor " + std::to_string(ibm) + " has " + std::to_string(a.count) +
                             " matrices for " + std::to_string(joints->size()) + " joints");
        }
    }
    const json& nodes = checks::root(ctx, "nodes");
    for (std::size_t i = 0; i < nodes.size(); ++i)
        if (nodes[i].contains("skin") && !nodes[i].contains("mesh"))
            ctx.warn(pointer("/nodes", i, "skin"), "the node has a skin but no mesh; ignored");
    checkSkinHierarchy(ctx);
    checkSkinnedMeshes(ctx);
}

namespace {

/// The node's local transform on `g`, as SceneBuilder sets it (matrix, else T·R·S).
void setLocal(Group& g, const tinygltf::Node& node) {
    if (node.matrix.size() == 16) {
        float m[16];
        for (int i = 0; i < 16; ++i) m[i] = float(node.matrix[std::size_t(i)]);
        g.setTransform(glm::make_mat4(m));
        return;
    }
    if (node.translation.size() == 3)
        g.setTranslation(glm::vec3(float(node.translation[0]), float(node.translation[1]), float(node.translation[2])));
    if (node.rotation.size() == 4)
        g.setOrientation(glm::quat(float(node.rotation[3]), float(node.rotation[0]), float(node.rotation[1]),
                                   float(node.rotation[2])));
    if (node.scale.size() == 3)
        g.setScale(glm::vec3(float(node.scale[0]), float(node.scale[1]), float(node.scale[2])));
}

/// Element k of the result is element corners[k] of `a` (identity when corners is empty).
template <class T> std::vector<T> gatherValues(const std::vector<T>& a, std::size_t n, const std::vector<std::uint32_t>& corners) {
    if (corners.empty()) return a;
    std::vector<T> out(corners.size() * n);
    for (std::size_t k = 0; k < corners.size(); ++k)
        for (std::size_t c = 0; c < n; ++c) out[k * n + c] = a[std::size_t(corners[k]) * n + c];
    return out;
}

} // namespace

bool SkinBuilder::isSkinned(int node) const {
    const auto& n = ctx_.model.nodes[std::size_t(node)];
    return n.skin >= 0 && n.mesh >= 0;
}

const std::vector<glm::mat4>& SkinBuilder::inverseBind(int skin) {
    auto it = inverseBind_.find(skin);
    if (it != inverseBind_.end()) return it->second;
    const auto& s = ctx_.model.skins[std::size_t(skin)];
    std::vector<glm::mat4> m(s.joints.size(), glm::mat4(1.0f)); // absent: identities
    if (s.inverseBindMatrices >= 0) {
        const AccessorData a = readAccessor(ctx_, s.inverseBindMatrices);
        for (std::size_t j = 0; j < m.size(); ++j)
            for (int c = 0; c < 16; ++c) m[j][c / 4][c % 4] = a.get(j, c); // column-major, as glm
    }
    return inverseBind_.emplace(skin, std::move(m)).first->second;
}

Ref<Group> SkinBuilder::mirror(int skin, std::vector<Ref<Node>>& joints) {
    const auto& nodes = ctx_.model.nodes;
    if (parents_.empty()) {
        parents_.assign(nodes.size(), -1);
        for (std::size_t i = 0; i < nodes.size(); ++i)
            for (int c : nodes[i].children) parents_[std::size_t(c)] = int(i);
    }
    auto root = std::make_shared<Group>();
    root->setName(ctx_.model.skins[std::size_t(skin)].name.empty() ? "skeleton" // else the skin's name
                                                                      : ctx_.model.skins[std::size_t(skin)].name);
    setExtras(*root, ctx_.doc["skins"][std::size_t(skin)]);
    std::map<int, Ref<Group>> made;
    // Each joint and its ancestors, parents first (the hierarchy is acyclic: validated).
    auto make = [&](auto& self, int n) -> Ref<Group> {
        if (auto it = made.find(n); it != made.end()) return it->second;
        auto g = std::make_shared<Group>();
        g->setName(nodes[std::size_t(n)].name);
        setLocal(*g, nodes[std::size_t(n)]);
        (parents_[std::size_t(n)] >= 0 ? self(self, parents_[std::size_t(n)]) : root)->addChild(g);
        objects_.nodes[std::size_t(n)].push_back(g.get());
        made.emplace(n, g);
        return g;
    };
    const auto& s = ctx_.model.skins[std::size_t(skin)];
    for (int j : s.joints) joints.push_back(make(make, j));
    return root;
}

SkinBuilder::JointArrays SkinBuilder::jointArrays(int mesh, int k, int skin, std::size_t sourceCount,
                                                  const std::vector<std::uint32_t>& corners) {
    const auto key = std::make_tuple(mesh, k, skin);
    if (auto it = arrays_.find(key); it != arrays_.end()) return it->second;
    const auto& prim = ctx_.model.meshes[std::size_t(mesh)].primitives[std::size_t(k)];
    const std::string path = pointer("/meshes", mesh, "primitives", k, "attributes");
    auto j = prim.attributes.find("JOINTS_0"), w = prim.attributes.find("WEIGHTS_0");
    if (j == prim.attributes.end() || w == prim.attributes.end()) {
        ctx_.warn(path, "a skinned primitive without JOINTS_0 and WEIGHTS_0; drawn unskinned");
        return arrays_.emplace(key, JointArrays{}).first->second;
    }
    if (prim.attributes.count("JOINTS_1") || prim.attributes.count("WEIGHTS_1"))
        ctx_.warn(pointer(path, "JOINTS_1"),
                  "more than four joint influences per vertex are not supported; JOINTS_1/WEIGHTS_1 ignored");
    const AccessorData joints = readAccessor(ctx_, j->second), weights = readAccessor(ctx_, w->second);
    const std::string jp = pointer(path, "JOINTS_0"), wp = pointer(path, "WEIGHTS_0");
    if (joints.components != 4 || (joints.componentType != 5121 && joints.componentType != 5123))
        ctx_.fail(Kind::Malformed, jp,
                  "accessor " + std::to_string(joints.index) + " is not VEC4 UNSIGNED_BYTE or UNSIGNED_SHORT");
    if (weights.components != 4 ||
        !(weights.componentType == 5126 ||
          ((weights.componentType == 5121 || weights.componentType == 5123) && weights.normalized)))
        ctx_.fail(Kind::Malformed, wp,
                  "accessor " + std::to_string(weights.index) +
                      " is not VEC4 FLOAT or normalized UNSIGNED_BYTE or UNSIGNED_SHORT");
    for (const AccessorData* a : {&joints, &weights})
        if (a->count != sourceCount)
            ctx_.fail(Kind::Malformed, a == &joints ? jp : wp,
                      "accessor " + std::to_string(a->index) + " has " + std::to_string(a->count) +
                          " elements, POSITION has " + std::to_string(sourceCount));
    const std::size_t jointCount = ctx_.model.skins[std::size_t(skin)].joints.size();
    std::vector<std::uint16_t> ji(sourceCount * 4);
    std::vector<float> wv(sourceCount * 4);
    for (std::size_t v = 0; v < sourceCount; ++v)
        for (int c = 0; c < 4; ++c) {
            const std::size_t at = v * 4 + std::size_t(c);
            const std::uint32_t index = std::uint32_t(joints.get(v, c));
            wv[at] = weights.get(v, c);
            if (index >= jointCount && wv[at] != 0.0f)
                ctx_.fail(Kind::Malformed, jp,
                          "accessor " + std::to_string(joints.index) + ": vertex " + std::to_string(v) +
                              " uses joint " + std::to_string(index) + ", the skin has " +
                              std::to_string(jointCount) + " joints");
            ji[at] = index < jointCount ? std::uint16_t(index) : 0; // weight 0: no influence
        }
    ji = gatherValues(ji, 4, corners);
    wv = gatherValues(wv, 4, corners);
    const int n = int(ji.size() / 4);
    JointArrays out;
    out.indices = std::make_shared<VertexArray>(n, 4, VertexArray::UNSIGNED_SHORT);
    out.indices->set(0, n, std::span<const std::uint16_t>(ji));
    out.weights = std::make_shared<VertexArray>(n, 4, VertexArray::FLOAT);
    out.weights->set(0, n, std::span<const float>(wv));
    return arrays_.emplace(key, out).first->second;
}

SkinBuilder::Built SkinBuilder::build(int node, int k, const Ref<VertexBuffer>& vertices,
                                      const Ref<IndexBuffer>& indices, const Ref<Appearance>& appearance,
                                      std::size_t sourceCount, const std::vector<std::uint32_t>& corners,
                                      const std::vector<glm::vec3>& positions) {
    const auto& n = ctx_.model.nodes[std::size_t(node)];
    Built out;
    const JointArrays arrays = jointArrays(n.mesh, k, n.skin, sourceCount, corners);
    if (!arrays.indices) return out;
    std::vector<Ref<Node>> joints;
    auto skeleton = mirror(n.skin, joints);
    out.mesh = std::make_shared<SkinnedMesh>(vertices, std::vector<Ref<IndexBuffer>>{indices},
                                             std::vector<Ref<Appearance>>{appearance}, skeleton);
    const auto& ibm = inverseBind(n.skin);
    out.mesh->setJoints(joints, ibm, arrays.indices, arrays.weights);

    // The rest pose in world space (the mesh is at the World's root): for the default camera.
    std::vector<glm::mat4> skin(joints.size());
    for (std::size_t j = 0; j < joints.size(); ++j) {
        glm::mat4 toMesh(1.0f);
        out.mesh->getBoneToMesh(*joints[j], toMesh);
        skin[j] = toMesh * ibm[j];
    }
    out.bounds.reserve(positions.size());
    for (std::size_t v = 0; v < positions.size(); ++v) {
        glm::vec4 p(0.0f);
        float sum = 0.0f;
        for (int c = 0; c < 4; ++c) {
            const float w = arrays.weights->getFloat(int(v), c);
            if (w == 0.0f) continue;
            p += w * (skin[std::size_t(arrays.indices->getFloat(int(v), c))] * glm::vec4(positions[v], 1.0f));
            sum += w;
        }
        out.bounds.push_back(sum > 0.0f ? glm::vec3(p) : positions[v]);
    }
    meshes_.push_back(out.mesh);
    return out;
}

} // namespace tessera::loaders::gltf
