// Picker: see Picker.h.
#include "pick/Picker.h"

#include "pick/PickPositions.h"

#include <engine/SkinnedMesh.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <limits>

namespace tessera::pick {

// The one writer of RayIntersection's fields (a friend of it).
struct ResultWriter {
    static void set(RayIntersection& ri, Node* node, float distance, int submesh,
                    const std::array<float, RayIntersection::MAX_TEXTURE_UNITS>& s,
                    const std::array<float, RayIntersection::MAX_TEXTURE_UNITS>& t,
                    const std::array<float, 3>& normal, const std::array<float, 6>& ray) {
        ri.intersected_ = node;
        ri.distance_ = distance;
        ri.submesh_ = submesh;
        ri.s_ = s;
        ri.t_ = t;
        ri.normal_ = normal;
        ri.ray_ = ray;
    }
};

namespace {

bool isFinite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// The sides a submesh may be hit from, in terms of the ray's view (RayTriangle's Sides).
Sides sidesOf(const Appearance& app, bool mirrored) {
    const PolygonMode* pm = app.getPolygonMode().get();
    const auto culling = pm ? pm->getCulling() : PolygonMode::CULL_BACK;
    if (culling == PolygonMode::CULL_NONE) return {true, true};
    // Front faces run counter-clockwise (WINDING_CCW) as seen by the viewer.
    bool frontIsCcw = !pm || pm->getWinding() == PolygonMode::WINDING_CCW;
    if (mirrored) frontIsCcw = !frontIsCcw;
    const bool hitCcw = (culling == PolygonMode::CULL_BACK) == frontIsCcw;
    return {hitCcw, !hitCcw};
}

// Vertex v's component c of a scaled-and-biased array (the renderer's formula),
// with GL's defaults for missing components (0, 0, 0, 1).
double component(const VertexArray& a, int v, int c, float scale, const glm::vec3& bias) {
    if (c >= a.getComponentCount()) return c == 3 ? 1.0 : 0.0;
    return static_cast<double>(a.getFloat(v, c) * scale + (c < 3 ? bias[c] : 0.0f));
}

} // namespace

Picker::Picker(const glm::dvec3& origin, const glm::dvec3& direction, int scope, bool mirrored)
    : origin_(origin), direction_(direction), space_(origin, direction), scope_(scope), mirrored_(mirrored) {}

bool Picker::run(const Group& group) {
    hit_.reset();
    // A NaN or infinite ray, or a zero direction, meets nothing.
    if (!isFinite(origin_) || !isFinite(direction_) || direction_ == glm::dvec3(0.0)) return false;
    if (!group.isPickingEnabled()) return false;
    for (const auto& child : group.children()) visit(*child, glm::dmat4(1.0));
    return hit_.has_value();
}

void Picker::visit(Node& node, const glm::dmat4& parentToGroup) {
    if (!node.isPickingEnabled()) return; // hierarchical: the whole subtree is out
    const glm::dmat4 toGroup = parentToGroup * glm::dmat4(node.getCompositeTransform());
    if (const auto* mesh = dynamic_cast<const Mesh*>(&node)) {
        if ((mesh->getScope() & scope_) != 0) pickMesh(*mesh, node, toGroup);
    }
    // Sprite3D is not picked (docs/api.md: left out) — the reference core hits scaled
    // sprites with camera picks only, against a quad that depends on the viewport.
    // A SkinnedMesh's skeleton is its child (M3G) though a Mesh is no Group.
    if (const auto* skinned = dynamic_cast<const SkinnedMesh*>(&node); skinned && skinned->getSkeleton())
        visit(*skinned->getSkeleton(), toGroup);
    if (const auto* group = dynamic_cast<const Group*>(&node))
        for (const auto& child : group->children()) visit(*child, toGroup);
}

void Picker::pickMesh(const Mesh& mesh, Node& node, const glm::dmat4& toGroup) {
    const std::vector<glm::vec4> local = objectSpacePositions(mesh);
    if (local.empty()) return;
    // Every vertex into the ray's space once; a vertex the transform sends to
    // infinity (w = 0) becomes NaN, which no triangle test accepts.
    std::vector<RayVertex> rv(local.size());
    for (std::size_t i = 0; i < local.size(); ++i) {
        const glm::dvec4 g = toGroup * glm::dvec4(local[i]);
        const glm::dvec3 p = glm::dvec3(g) / g.w;
        rv[i] = isFinite(p) ? space_.transform(p)
                            : RayVertex{std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0};
    }
    const auto count = static_cast<std::uint32_t>(local.size());
    for (int s = 0; s < mesh.getSubmeshCount(); ++s) {
        const auto& app = mesh.getAppearance(s);
        if (!app) continue; // not drawn, not picked
        const Sides sides = sidesOf(*app, mirrored_);
        const IndexBuffer& ib = *mesh.getIndexBuffer(s);
        if (ib.getPrimitiveType() != IndexBuffer::TRIANGLES) continue; // points and lines have no area to hit
        const auto& idx = ib.indices();
        for (std::size_t k = 0; k + 2 < idx.size(); k += 3) {
            const std::uint32_t a = idx[k], b = idx[k + 1], c = idx[k + 2];
            if (a >= count || b >= count || c >= count) continue; // buffer shrank after construction
            TriangleHit th;
            if (!intersectTriangle(rv[a], rv[b], rv[c], sides, th)) continue;
            if (hit_ && !(th.t < hit_->triangle.t)) continue;
            hit_ = Hit{&node, &mesh, s, {a, b, c}, th};
        }
    }
}

void Picker::fill(RayIntersection& ri) const {
    if (!hit_) return;
    const Hit& h = *hit_;
    const VertexBuffer& vb = *h.mesh->getVertexBuffer();
    const Appearance& app = *h.mesh->getAppearance(h.submesh);
    const std::array<double, 3> w{h.triangle.wa, h.triangle.wb, h.triangle.wc};
    const std::array<int, 3> v{static_cast<int>(h.indices[0]), static_cast<int>(h.indices[1]),
                               static_cast<int>(h.indices[2])};

    // Texture coordinates: interpolate (s, t, r, q), then the unit's texture matrix, then / q.
    std::array<float, RayIntersection::MAX_TEXTURE_UNITS> S{}, T{};
    for (int unit = 0; unit < RayIntersection::MAX_TEXTURE_UNITS; ++unit) {
        const Texture* tex = app.getTexture(unit).get();
        const int set = tex && tex->getCoordinateSet() >= 0 ? tex->getCoordinateSet() : unit;
        if (set >= VertexBuffer::MAX_TEXTURE_UNITS) continue;
        const VertexArray* tc = vb.getTexCoords(set).get();
        if (!tc) continue;
        const float scale = vb.getTexCoordScale(set);
        const glm::vec3& bias = vb.getTexCoordBias(set);
        glm::dvec4 str(0.0);
        for (int c = 0; c < 4; ++c)
            for (std::size_t i = 0; i < 3; ++i) str[c] += w[i] * component(*tc, v[i], c, scale, bias);
        if (tex) str = glm::dmat4(tex->getCompositeTransform()) * str;
        if (str.w != 0.0) str /= str.w;
        S[static_cast<std::size_t>(unit)] = static_cast<float>(str.x);
        T[static_cast<std::size_t>(unit)] = static_cast<float>(str.y);
    }

    // Normal, in the mesh's coordinates: interpolated vertex normals, else the
    // geometric normal of the triangle's front face.
    glm::dvec3 n(0.0);
    if (const VertexArray* na = vb.getNormals().get())
        for (std::size_t i = 0; i < 3; ++i)
            n += w[i] * glm::dvec3(na->getFloat(v[i], 0), na->getFloat(v[i], 1), na->getFloat(v[i], 2));
    if (!(glm::length(n) > 0.0) || !isFinite(n)) {
        const std::vector<glm::vec4> local = objectSpacePositions(*h.mesh);
        glm::dvec3 p[3];
        for (std::size_t i = 0; i < 3; ++i) {
            const glm::dvec4 q(local[h.indices[i]]);
            p[i] = glm::dvec3(q) / q.w;
        }
        n = glm::cross(p[1] - p[0], p[2] - p[0]);
        const PolygonMode* pm = app.getPolygonMode().get();
        if (pm && pm->getWinding() == PolygonMode::WINDING_CW) n = -n;
    }
    const double len = glm::length(n);
    const glm::dvec3 unit = len > 0.0 && std::isfinite(len) ? n / len : glm::dvec3(0.0, 0.0, 1.0);

    const std::array<float, 6> ray{static_cast<float>(origin_.x),    static_cast<float>(origin_.y),
                                   static_cast<float>(origin_.z),    static_cast<float>(direction_.x),
                                   static_cast<float>(direction_.y), static_cast<float>(direction_.z)};
    ResultWriter::set(ri, h.node, static_cast<float>(h.triangle.t), h.submesh, S, T,
                      {static_cast<float>(unit.x), static_cast<float>(unit.y), static_cast<float>(unit.z)}, ray);
}

} // namespace tessera::pick
