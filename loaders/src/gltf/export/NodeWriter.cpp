// Nodes: the World's tree → glTF nodes and the one scene. Nodes get indices in
// depth-first pre-order, which is also the importer's traversal order (so the
// first camera written is the one a plain reader picks). A Group's leading Mesh,
// Camera and Light children that carry nothing of their own (identity transform,
// default node state) are folded into the Group's node, undoing what the
// importer does when it makes one Group per glTF node (SceneBuilder.cpp).
#include "ExportState.h"

#include <engine/AnimationTrack.h>
#include <engine/Group.h>
#include <engine/MorphingMesh.h>
#include <engine/SkinnedMesh.h>
#include <engine/Sprite3D.h>

#include <glm/gtc/type_ptr.hpp>

#include <typeinfo>

namespace tessera::loaders::gltf::exporter {

namespace {

bool isIdentity(const glm::mat4& m) { return m == glm::mat4(1.0f); }

bool onlyWeightTracks(const Node& n) {
    for (int i = 0; i < n.getAnimationTrackCount(); ++i)
        if (n.getAnimationTrack(i)->getTargetProperty() != AnimationTrack::MORPH_WEIGHTS) return false;
    return true;
}

/// Nothing of its own beyond its content: it can ride on its parent's node. A node
/// with transform tracks keeps a node of its own, which its channels target; a
/// MorphingMesh's weight tracks target the node its mesh is on, so they may fold.
bool foldable(const State& s, const Node& n) {
    const bool tracksFold = dynamic_cast<const MorphingMesh*>(&n) ? onlyWeightTracks(n)
                                                                    : n.getAnimationTrackCount() == 0;
    return !s.omit.count(&n) && tracksFold && n.getTranslation() == glm::vec3(0.0f) &&
           n.getOrientationQuat() == glm::quat(1.0f, 0.0f, 0.0f, 0.0f) && n.getScale() == glm::vec3(1.0f) &&
           isIdentity(n.getTransform()) && n.getAlphaFactor() == 1.0f && n.isRenderingEnabled() &&
           n.isPickingEnabled() && n.getScope() == -1 && n.getAlignmentTarget(Node::Z_AXIS) == Node::NONE &&
           n.getAlignmentTarget(Node::Y_AXIS) == Node::NONE;
}

bool sameTracks(const Node& a, const Node& b) {
    if (a.getAnimationTrackCount() != b.getAnimationTrackCount()) return false;
    for (int i = 0; i < a.getAnimationTrackCount(); ++i)
        if (a.getAnimationTrack(i) != b.getAnimationTrack(i)) return false;
    return true;
}

/// Whether Mesh child `c` can join `meshes` in its parent's glTF mesh: glTF gives
/// every primitive of a mesh the same morph targets and one set of weights, so
/// plain Meshes fold with plain ones, MorphingMeshes with MorphingMeshes of as many
/// targets, the same weights and the same weight tracks.
bool foldsInto(const State& s, const Node& c, const std::vector<const Mesh*>& meshes) {
    if ((typeid(c) != typeid(Mesh) && typeid(c) != typeid(MorphingMesh)) || !foldable(s, c)) return false;
    if (meshes.empty()) return true;
    const auto* morph = dynamic_cast<const MorphingMesh*>(&c);
    const auto* first = dynamic_cast<const MorphingMesh*>(meshes.front());
    if (!morph || !first) return !morph && !first;
    return morph->getMorphTargetCount() == first->getMorphTargetCount() &&
           morph->getWeights() == first->getWeights() && sameTracks(*morph, *first);
}

void refuseUnsupported(const State& s, const Node& n) {
    if (dynamic_cast<const Sprite3D*>(&n))
        s.fail(describe(n) + ": glTF has no sprites (Sprite3D cannot be written)");
    if (dynamic_cast<const SkinnedMesh*>(&n))
        s.fail(describe(n) + ": skinned meshes are not written yet");
    if (dynamic_cast<const World*>(&n))
        s.fail(describe(n) + ": a World inside a World cannot be written");
}

void writeTransform(State& s, json& out, const Node& n) {
    const std::string what = describe(n) + "'s transform";
    if (!isIdentity(n.getTransform())) {
        const glm::mat4 c = n.getCompositeTransform();
        out["matrix"] = numbers(std::span<const float>(glm::value_ptr(c), 16), what);
        return;
    }
    const glm::vec3& t = n.getTranslation();
    const glm::quat& q = n.getOrientationQuat();
    const glm::vec3& sc = n.getScale();
    if (t != glm::vec3(0.0f)) out["translation"] = numbers(std::span<const float>(&t[0], 3), what);
    if (q != glm::quat(1.0f, 0.0f, 0.0f, 0.0f)) {
        const float xyzw[4] = {q.x, q.y, q.z, q.w};
        out["rotation"] = numbers(xyzw, what);
    }
    if (sc != glm::vec3(1.0f)) out["scale"] = numbers(std::span<const float>(&sc[0], 3), what);
    (void)s;
}

void addLight(State& s, json& node, const Light& light) {
    node["extensions"]["KHR_lights_punctual"] = {{"light", writeLight(s, light)}};
    s.extensionsUsed.insert("KHR_lights_punctual");
}

int writeNode(State& s, const Node& n) {
    refuseUnsupported(s, n);
    const int index = s.append("nodes", json::object());
    s.nodeIndex[&n] = index;
    json out = json::object();
    if (!n.getName().empty()) out["name"] = n.getName();
    writeTransform(s, out, n);
    if (json e = m3gNodeOrNull(n); !e.is_null()) {
        out["extensions"]["TESSERA_m3g"] = std::move(e);
        s.extensionsUsed.insert("TESSERA_m3g");
    }

    if (auto* g = dynamic_cast<const Group*>(&n)) {
        const auto& children = g->children();
        std::size_t i = 0;
        std::vector<const Mesh*> meshes;
        for (; i < children.size(); ++i) {
            const Node& c = *children[i];
            if (!foldsInto(s, c, meshes)) break;
            meshes.push_back(static_cast<const Mesh*>(&c));
            s.nodeIndex[&c] = index;
        }
        if (!meshes.empty())
            if (int m = writeMesh(s, meshes); m >= 0) out["mesh"] = m;
        // typeid of a plain pointer: clang warns of an operand with side effects (operator*).
        const Node* next = i < children.size() ? children[i].get() : nullptr;
        if (next && typeid(*next) == typeid(Camera) && foldable(s, *next)) {
            const auto& camera = static_cast<const Camera&>(*next);
            out["camera"] = writeCamera(s, camera);
            s.cameraOrder.push_back(&camera);
            s.nodeIndex[&camera] = index;
            ++i;
        }
        next = i < children.size() ? children[i].get() : nullptr;
        if (next && typeid(*next) == typeid(Light) && foldable(s, *next)) {
            addLight(s, out, static_cast<const Light&>(*children[i]));
            s.nodeIndex[children[i].get()] = index;
            ++i;
        }
        json kids = json::array();
        for (; i < children.size(); ++i)
            if (!s.omit.count(children[i].get())) kids.push_back(writeNode(s, *children[i]));
        if (!kids.empty()) out["children"] = std::move(kids);
    } else if (auto* mesh = dynamic_cast<const Mesh*>(&n)) {
        if (int m = writeMesh(s, {mesh}); m >= 0) out["mesh"] = m;
    } else if (auto* camera = dynamic_cast<const Camera*>(&n)) {
        out["camera"] = writeCamera(s, *camera);
        s.cameraOrder.push_back(camera);
    } else if (auto* light = dynamic_cast<const Light*>(&n)) {
        addLight(s, out, *light);
    } else {
        s.fail(describe(n) + ": this kind of node cannot be written");
    }
    s.doc["nodes"][std::size_t(index)] = std::move(out);
    return index;
}

} // namespace

void writeNodes(State& s, const World& world) {
    json scene = json::object();
    if (!world.getName().empty()) scene["name"] = world.getName();
    json roots = json::array();
    const bool wrap = !isIdentity(world.getCompositeTransform()) || m3gNodeOrNull(world) != nullptr;
    if (wrap) {
        // The World's own transform and state: carried by one root node.
        const int index = s.append("nodes", json::object());
        json out = {{"name", world.getName()}};
        writeTransform(s, out, world);
        if (json e = m3gNodeOrNull(world); !e.is_null()) {
            out["extensions"]["TESSERA_m3g"] = std::move(e);
            s.extensionsUsed.insert("TESSERA_m3g");
        }
        json kids = json::array();
        for (const auto& c : world.children())
            if (!s.omit.count(c.get())) kids.push_back(writeNode(s, *c));
        if (!kids.empty()) out["children"] = std::move(kids);
        s.doc["nodes"][std::size_t(index)] = std::move(out);
        roots.push_back(index);
    } else {
        for (const auto& c : world.children())
            if (!s.omit.count(c.get())) roots.push_back(writeNode(s, *c));
    }
    if (!roots.empty()) scene["nodes"] = std::move(roots); // glTF: at least one when present
    if (json e = m3gSceneOrNull(s, world); !e.is_null()) {
        scene["extensions"]["TESSERA_m3g"] = std::move(e);
        s.extensionsUsed.insert("TESSERA_m3g");
    }
    s.doc["scenes"] = json::array({std::move(scene)});
    s.doc["scene"] = 0;
}

} // namespace tessera::loaders::gltf::exporter
