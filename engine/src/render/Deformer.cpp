// Deformer: see Deformer.h. Morphing blends the raw array values and then applies
// the base's scale and bias (MorphingMesh.h); skinning transforms the base's
// float streams (scale and bias applied) by blended bone matrices (SkinnedMesh.h).
#include "render/Deformer.h"

#include <engine/MorphingMesh.h>
#include <engine/SkinnedMesh.h>

#include "detail/Check.h"

#include <algorithm>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/mat3x3.hpp>
#include <limits>

namespace tessera::render {
namespace {

void appendRevisions(const VertexBuffer& b, std::vector<unsigned>& r) {
    r.push_back(b.revision());
    for (const Object3D* o : b.getReferences()) r.push_back(o->revision());
}

void appendMatrix(const glm::mat4& m, std::vector<float>& v) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) v.push_back(m[c][r]);
}

void updateBounds(VertexStreams& s) {
    s.boundsMin = s.boundsMax = glm::vec3(0.0f);
    if (s.vertexCount == 0 || s.positionComponents == 0) return;
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
    const auto pc = static_cast<std::size_t>(s.positionComponents);
    for (std::size_t v = 0; v < static_cast<std::size_t>(s.vertexCount); ++v)
        for (std::size_t c = 0; c < 3; ++c) {
            const float x = c < pc ? s.positions[v * pc + c] : 0.0f;
            lo[static_cast<int>(c)] = std::min(lo[static_cast<int>(c)], x);
            hi[static_cast<int>(c)] = std::max(hi[static_cast<int>(c)], x);
        }
    s.boundsMin = lo;
    s.boundsMax = hi;
}

// ---------------------------------------------------------------- morphing

// R = B + Σ wᵢ (Tᵢ − B) over the raw values of one array, then value · scale + bias.
template <class Get>
std::vector<float> morphArray(const MorphingMesh& mesh, const VertexArray& base, Get targetArray, const char* what,
                              float scale, const glm::vec3& bias, bool clamp01) {
    const std::vector<float> b = base.toFloats();
    std::vector<double> acc(b.begin(), b.end());
    const auto& weights = mesh.getWeights();
    for (int i = 0; i < mesh.getMorphTargetCount(); ++i) {
        const VertexArray* t = targetArray(*mesh.getMorphTarget(i));
        if (!t || t->getComponentCount() != base.getComponentCount() || t->getVertexCount() != base.getVertexCount())
            raiseError(ErrorCode::IllegalState, detail::concat("MorphingMesh: target ", i, " ", what,
                                                               " no longer match the base's"));
        const double w = weights[static_cast<std::size_t>(i)];
        if (w == 0.0) continue;
        const std::vector<float> tv = t->toFloats();
        for (std::size_t k = 0; k < acc.size(); ++k) acc[k] += w * (static_cast<double>(tv[k]) - b[k]);
    }
    const auto n = static_cast<std::size_t>(base.getComponentCount());
    std::vector<float> out(acc.size());
    for (std::size_t k = 0; k < acc.size(); ++k) {
        const std::size_t c = k % n;
        double x = acc[k] * scale + (c < 3 ? bias[static_cast<int>(c)] : 0.0f);
        if (clamp01) x = std::clamp(x, 0.0, 1.0);
        out[k] = static_cast<float>(x);
    }
    return out;
}

void morph(const MorphingMesh& mesh, VertexStreams& s) {
    const VertexBuffer& b = *mesh.getVertexBuffer();
    if (const auto& p = b.getPositions())
        s.positions = morphArray(mesh, *p, [](const VertexBuffer& t) { return t.getPositions().get(); }, "positions",
                                 b.getPositionScale(), b.getPositionBias(), false);
    if (const auto& n = b.getNormals())
        s.normals = morphArray(mesh, *n, [](const VertexBuffer& t) { return t.getNormals().get(); }, "normals", 1.0f,
                               glm::vec3(0.0f), false);
    if (const auto& c = b.getColors())
        s.colors = morphArray(mesh, *c, [](const VertexBuffer& t) { return t.getColors().get(); }, "colours", 1.0f,
                              glm::vec3(0.0f), true);
    for (int u = 0; u < VertexBuffer::MAX_TEXTURE_UNITS; ++u)
        if (const auto& t = b.getTexCoords(u))
            s.texCoords[static_cast<std::size_t>(u)] =
                morphArray(mesh, *t, [u](const VertexBuffer& tb) { return tb.getTexCoords(u).get(); },
                           "texture coordinates", b.getTexCoordScale(u), b.getTexCoordBias(u), false);
    updateBounds(s);
}

// ---------------------------------------------------------------- skinning

struct SkinMatrix {
    glm::mat4 position; ///< Sᵢ = Mᵢ · Bᵢ⁻¹ (M3G) or Jᵢ · IBMᵢ (glTF)
    glm::mat3 normal;   ///< inverse transpose of Sᵢ's upper 3 × 3
};

SkinMatrix skinMatrix(const glm::mat4& s) {
    const glm::mat3 m(s);
    const float d = glm::determinant(m);
    // A singular bone flattens the mesh; its normals then keep the plain 3 × 3.
    return {s, d != 0.0f && std::isfinite(d) ? glm::inverseTranspose(m) : m};
}

// The current bone → mesh matrix of `node`, or none when it left the mesh; the
// comparison inputs get a flag and the matrix.
bool boneToMesh(const SkinnedMesh& mesh, const Node& node, glm::mat4& m, std::vector<float>& values) {
    const bool under = mesh.getBoneToMesh(node, m);
    values.push_back(under ? 1.0f : 0.0f);
    if (under) appendMatrix(m, values);
    return under;
}

// Per vertex: Σ fᵢ · Sᵢ applied to its position and normal, as accumulators.
struct SkinAccumulator {
    std::vector<glm::dvec4> position;
    std::vector<glm::dvec3> normal;
    std::vector<double> weight;
    explicit SkinAccumulator(std::size_t n) : position(n), normal(n), weight(n, 0.0) {}
};

void write(const VertexStreams& in, const SkinAccumulator& a, VertexStreams& out) {
    const auto n = static_cast<std::size_t>(in.vertexCount);
    const auto pc = static_cast<std::size_t>(in.positionComponents);
    const std::size_t outPc = pc == 4 ? 4 : 3; // 2D positions may leave their plane
    if (pc > 0) {
        out.positionComponents = static_cast<int>(outPc);
        out.positions.assign(n * outPc, 0.0f);
        for (std::size_t v = 0; v < n; ++v)
            for (std::size_t c = 0; c < outPc; ++c) {
                const float original = c < pc ? in.positions[v * pc + c] : 0.0f;
                out.positions[v * outPc + c] =
                    a.weight[v] == 0.0 ? original : static_cast<float>(a.position[v][static_cast<int>(c)]);
            }
    }
    if (!in.normals.empty())
        for (std::size_t v = 0; v < n; ++v)
            if (a.weight[v] != 0.0)
                for (std::size_t c = 0; c < 3; ++c)
                    out.normals[v * 3 + c] = static_cast<float>(a.normal[v][static_cast<int>(c)]);
    updateBounds(out);
}

glm::vec4 positionOf(const VertexStreams& s, std::size_t v) {
    const auto pc = static_cast<std::size_t>(s.positionComponents);
    glm::vec4 p(0, 0, 0, 1);
    for (std::size_t c = 0; c < pc && c < 4; ++c) p[static_cast<int>(c)] = s.positions[v * pc + c];
    return p;
}

void accumulate(SkinAccumulator& a, const VertexStreams& s, std::size_t v, double f, const SkinMatrix& m) {
    if (s.positionComponents > 0) a.position[v] += f * glm::dvec4(m.position * positionOf(s, v));
    if (!s.normals.empty()) {
        const glm::vec3 n(s.normals[v * 3], s.normals[v * 3 + 1], s.normals[v * 3 + 2]);
        a.normal[v] += f * glm::dvec3(m.normal * n);
    }
}

// M3G: v' = Σ (wᵢ / Σw) · Mᵢ · Bᵢ⁻¹ · v over the vertex's bones.
void skinM3G(const SkinnedMesh& mesh, const std::vector<SkinMatrix>& matrices, const VertexStreams& in,
             VertexStreams& out) {
    const auto n = static_cast<std::size_t>(in.vertexCount);
    SkinAccumulator a(n);
    const auto& bones = mesh.bones();
    auto forEach = [&](auto&& f) {
        for (std::size_t b = 0; b < bones.size(); ++b) {
            if (bones[b].owner.expired()) continue;
            for (const auto& r : bones[b].ranges) {
                const auto first = static_cast<std::size_t>(r.firstVertex);
                const std::size_t last = std::min(n, first + static_cast<std::size_t>(r.numVertices));
                for (std::size_t v = first; v < last; ++v) f(b, v, r.weight);
            }
        }
    };
    forEach([&](std::size_t, std::size_t v, int w) { a.weight[v] += w; });
    forEach([&](std::size_t b, std::size_t v, int w) { accumulate(a, in, v, w / a.weight[v], matrices[b]); });
    write(in, a, out);
}

// glTF: v' = Σ wᵢ · Jᵢ · IBMᵢ · v over the vertex's four influences, weights as given.
void skinGltf(const SkinnedMesh& mesh, const std::vector<SkinMatrix>& matrices, const VertexStreams& in,
              VertexStreams& out) {
    const auto n = static_cast<std::size_t>(in.vertexCount);
    SkinAccumulator a(n);
    const VertexArray& joints = *mesh.getJointIndices();
    const VertexArray& weights = *mesh.getJointWeights();
    for (std::size_t v = 0; v < n; ++v) {
        double sum = 0.0;
        for (int c = 0; c < 4; ++c) {
            const double w = weights.getFloat(static_cast<int>(v), c);
            if (w == 0.0) continue;
            const auto j = static_cast<std::size_t>(joints.getFloat(static_cast<int>(v), c));
            accumulate(a, in, v, w, matrices[j]);
            sum += w;
        }
        a.weight[v] = sum; // 0 ⇒ left unskinned (write())
    }
    write(in, a, out);
}

} // namespace

const VertexStreams& Deformer::streams(const Mesh& mesh, GeometryCache& geometry) {
    const auto* morphing = dynamic_cast<const MorphingMesh*>(&mesh);
    const auto* skinned = dynamic_cast<const SkinnedMesh*>(&mesh);
    const VertexBuffer& vb = *mesh.getVertexBuffer();
    if (!morphing && !skinned) return geometry.streams(vb);

    // The inputs, gathered every call (cheap next to deforming) and compared.
    std::vector<unsigned> revisions;
    std::vector<float> values;
    std::vector<SkinMatrix> matrices;
    appendRevisions(vb, revisions);
    if (morphing) {
        revisions.push_back(1u); // kind
        for (int i = 0; i < morphing->getMorphTargetCount(); ++i) appendRevisions(*morphing->getMorphTarget(i), revisions);
        values = morphing->getWeights();
    } else {
        revisions.push_back(2u);
        revisions.push_back(skinned->bindingRevision());
        if (const auto& j = skinned->getJointIndices()) revisions.push_back(j->revision());
        if (const auto& w = skinned->getJointWeights()) revisions.push_back(w->revision());
        if (!skinned->getJoints().empty()) {
            const auto& joints = skinned->getJoints();
            for (std::size_t i = 0; i < joints.size(); ++i) {
                glm::mat4 j(1.0f);
                const glm::mat4& ibm = skinned->getInverseBindMatrices()[i];
                // A joint that left the mesh keeps its bind pose: J · IBM = I.
                matrices.push_back(skinMatrix(boneToMesh(*skinned, *joints[i], j, values) ? j * ibm : glm::mat4(1.0f)));
            }
        } else {
            for (const auto& b : skinned->bones()) {
                glm::mat4 m(1.0f);
                const bool live = !b.owner.expired();
                revisions.push_back(live ? 1u : 0u);
                // A bone that left the mesh keeps its at-rest pose: M · B⁻¹ = I.
                matrices.push_back(skinMatrix(live && boneToMesh(*skinned, *b.node, m, values) ? m * b.meshToBoneAtRest
                                                                                              : glm::mat4(1.0f)));
            }
        }
    }

    Entry& e = entries_[&mesh];
    const auto self = mesh.weak_from_this();
    const bool sameOwner = !e.owner.expired() && !e.owner.owner_before(self) && !self.owner_before(e.owner);
    if (sameOwner && e.revisions == revisions && e.values == values) return e.streams;

    const VertexStreams& base = geometry.streams(vb);
    VertexStreams s = base; // layout, default arrays, texture coordinates for skinning
    if (morphing)
        morph(*morphing, s);
    else if (!skinned->getJoints().empty())
        skinGltf(*skinned, matrices, base, s);
    else
        skinM3G(*skinned, matrices, base, s);
    e.owner = self;
    e.revisions = std::move(revisions);
    e.values = std::move(values);
    e.streams = std::move(s);
    e.streams.version = nextStreamsVersion();
    ++recomputations_;
    return e.streams;
}

void Deformer::collectGarbage() {
    std::erase_if(entries_, [](const auto& kv) { return kv.second.owner.expired(); });
}

} // namespace tessera::render
