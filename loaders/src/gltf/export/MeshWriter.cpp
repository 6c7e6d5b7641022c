// Meshes: the Meshes folded into one node → one glTF mesh, a primitive per
// submesh (TRIANGLES, or the LINES / POINTS the IndexBuffer says); a
// MorphingMesh's targets as each primitive's morph targets and its weights as the
// mesh's. Positions and texture coordinates are written as floats
// with the VertexBuffer's scale and bias applied (glTF has neither); normals and
// colours as the floats the engine uses. Colours are written only where the
// engine uses them (unlit, or lit with vertex colour tracking), and as they are:
// the material writer makes the baseColorFactor the importer multiplies them
// with 1 wherever colours are written. A submesh without an
// Appearance is not drawn in M3G, so it is not written.
#include "ExportState.h"

#include <engine/MorphingMesh.h>

#include <glm/gtc/matrix_access.hpp>

#include <cstdio>

namespace tessera::loaders::gltf::exporter {

namespace {

std::string key(const char* kind, const void* p, float scale, const glm::vec3& bias) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "%s:%p:%a:%a:%a:%a", kind, p, double(scale), double(bias.x), double(bias.y),
                  double(bias.z));
    return buf;
}

/// Scaled and biased values with `width` components (missing ones are 0 before
/// the bias, as M3G pads).
std::vector<float> scaled(const VertexArray& a, int width, float scale, const glm::vec3& bias) {
    std::vector<float> out(std::size_t(a.getVertexCount()) * std::size_t(width));
    for (int v = 0; v < a.getVertexCount(); ++v)
        for (int c = 0; c < width; ++c) {
            const float x = c < a.getComponentCount() ? a.getFloat(v, c) : 0.0f;
            out[std::size_t(v) * std::size_t(width) + std::size_t(c)] = x * scale + bias[c];
        }
    return out;
}

int cached(State& s, const std::string& k, const std::function<int()>& make) {
    if (auto it = s.accessorCache.find(k); it != s.accessorCache.end()) return it->second;
    const int index = make();
    s.accessorCache.emplace(k, index);
    return index;
}

bool sameArray(const VertexArray* a, const VertexArray* b) {
    return a == b || (a && b && a->getComponentCount() == b->getComponentCount() && a->toFloats() == b->toFloats());
}

/// A MorphingMesh's targets as glTF's displacements of the base: POSITION (the
/// engine blends raw values and then applies the base's scale and bias, so the
/// displacement is scale · (T − B)) and NORMAL (T − B, when the base has normals
/// and some differ). The importer reads only those two, so a target whose colours
/// or texture coordinates differ from the base's is refused.
json morphTargets(State& s, const MorphingMesh& mesh) {
    const VertexBuffer& base = *mesh.getVertexBuffer();
    const float scale = base.getPositionScale();
    const glm::vec3 none(0.0f);
    const std::vector<float> basePositions = scaled(*base.getPositions(), 3, 1.0f, none);
    json targets = json::array();
    for (int t = 0; t < mesh.getMorphTargetCount(); ++t) {
        const VertexBuffer& target = *mesh.getMorphTarget(t);
        const std::string who = describe(mesh) + ": morph target " + std::to_string(t);
        bool moves = !sameArray(base.getColors().get(), target.getColors().get());
        for (int unit = 0; unit < VertexBuffer::MAX_TEXTURE_UNITS; ++unit)
            moves = moves || !sameArray(base.getTexCoords(unit).get(), target.getTexCoords(unit).get());
        if (moves)
            s.fail(who + " moves colours or texture coordinates; glTF morph targets are written with POSITION "
                         "and NORMAL only");
        json out = json::object();
        // Keyed on the base too: a displacement depends on both.
        const std::string positionKey = key("MP", &target, scale, none) + key("B", base.getPositions().get(), 1, none);
        out["POSITION"] = cached(s, positionKey, [&] {
            std::vector<float> d = scaled(*target.getPositions(), 3, 1.0f, none);
            for (std::size_t i = 0; i < d.size(); ++i) d[i] = scale * (d[i] - basePositions[i]);
            return writeFloatAccessor(s, d, 3, true, 34962);
        });
        if (const VertexArray* n = base.getNormals().get(); n && !sameArray(n, target.getNormals().get()))
            out["NORMAL"] = cached(s, key("MN", &target, 1.0f, none) + key("B", n, 1, none), [&] {
                std::vector<float> d = target.getNormals()->toFloats();
                const std::vector<float> b = n->toFloats();
                for (std::size_t i = 0; i < d.size(); ++i) d[i] -= b[i];
                return writeFloatAccessor(s, d, 3, false, 34962);
            });
        targets.push_back(std::move(out));
    }
    return targets;
}

} // namespace

int writeMesh(State& s, const std::vector<const Mesh*>& meshes) {
    json primitives = json::array();
    for (const Mesh* mesh : meshes) {
        const VertexBuffer& vb = *mesh->getVertexBuffer();
        const std::string who = describe(*mesh);
        const auto* morph = dynamic_cast<const MorphingMesh*>(mesh);
        const json targets = morph ? morphTargets(s, *morph) : json();
        const bool flip = glm::determinant(mesh->getWorldTransform()) < 0.0f;
        const VertexArray* positions = vb.getPositions().get();
        if (!positions) s.fail(who + " has no positions");
        if (positions->getComponentCount() == 4) s.fail(who + ": 4-component positions cannot be written");

        for (int k = 0; k < mesh->getSubmeshCount(); ++k) {
            const Appearance* app = mesh->getAppearance(k).get();
            const IndexBuffer* ib = mesh->getIndexBuffer(k).get();
            if (!app || ib->getIndexCount() == 0) continue; // not drawn (and glTF accessors need count >= 1)
            bool writeColors = false;
            json prim = json::object();
            prim["material"] = writeMaterial(s, app, vb, flip, *mesh, writeColors);
            json attributes = json::object();
            attributes["POSITION"] = cached(s, key("P", positions, vb.getPositionScale(), vb.getPositionBias()), [&] {
                return writeFloatAccessor(s, scaled(*positions, 3, vb.getPositionScale(), vb.getPositionBias()), 3,
                                          true, 34962);
            });
            if (const VertexArray* n = vb.getNormals().get())
                attributes["NORMAL"] = cached(s, key("N", n, 1.0f, glm::vec3(0.0f)), [&] {
                    return writeFloatAccessor(s, n->toFloats(), 3, false, 34962);
                });
            if (const VertexArray* c = vb.getColors().get(); c && writeColors) {
                // Written as they are: tracked or unlit colours go under baseColorFactor 1
                // (writeMaterial), so COLOR_0 alone gives back the engine's colours.
                attributes["COLOR_0"] = cached(s, key("C", c, 1.0f, glm::vec3(0.0f)), [&] {
                    return writeFloatAccessor(s, c->toFloats(), c->getComponentCount(), false, 34962);
                });
            }
            for (int unit = 0; unit < VertexBuffer::MAX_TEXTURE_UNITS; ++unit) {
                const VertexArray* t = vb.getTexCoords(unit).get();
                if (!t) continue;
                if (t->getComponentCount() > 2)
                    s.fail(who + ": texture coordinate set " + std::to_string(unit) + " has " +
                           std::to_string(t->getComponentCount()) + " components; glTF's have 2");
                const float scale = vb.getTexCoordScale(unit);
                const glm::vec3 bias = vb.getTexCoordBias(unit);
                attributes["TEXCOORD_" + std::to_string(unit)] = cached(s, key("T", t, scale, bias), [&] {
                    return writeFloatAccessor(s, scaled(*t, 2, scale, bias), 2, false, 34962);
                });
            }
            prim["attributes"] = std::move(attributes);
            prim["indices"] = cached(s, key("I", ib, 1.0f, glm::vec3(0.0f)),
                                     [&] { return writeIndexAccessor(s, ib->indices()); });
            // glTF modes: POINTS 0, LINES 1, TRIANGLES 4 (the default, left out).
            if (ib->getPrimitiveType() == IndexBuffer::LINES) prim["mode"] = 1;
            else if (ib->getPrimitiveType() == IndexBuffer::POINTS) prim["mode"] = 0;
            if (morph) prim["targets"] = targets;
            primitives.push_back(std::move(prim));
        }
    }
    if (primitives.empty()) return -1;
    json m = {{"primitives", std::move(primitives)}};
    if (!meshes.front()->getName().empty()) m["name"] = meshes.front()->getName();
    // The folded MorphingMeshes of a node share their weights (NodeWriter folds only those).
    if (auto* morph = dynamic_cast<const MorphingMesh*>(meshes.front()))
        m["weights"] = numbers(morph->getWeights(), describe(*morph) + "'s weights");
    return s.appendUnique("meshes", std::move(m));
}

} // namespace tessera::loaders::gltf::exporter
