// BumpColors: see BumpColors.h. The tangent frame and the derivation of tangents
// from texture coordinates follow Lengyel's method ("Computing Tangent Space Basis
// Vectors for an Arbitrary Mesh"): per triangle, the position derivatives along s
// and t, summed at its vertices, then T made orthogonal to N (Gram–Schmidt).
#include "render/BumpColors.h"

#include <cmath>
#include <functional>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace tessera::render {
namespace {

glm::vec3 at3(const std::vector<float>& v, std::size_t i, int components) {
    const std::size_t o = i * static_cast<std::size_t>(components);
    return {v[o], components > 1 ? v[o + 1] : 0.0f, components > 2 ? v[o + 2] : 0.0f};
}

/// A unit vector, or `fallback` when v is zero or not finite.
glm::vec3 unitOr(const glm::vec3& v, const glm::vec3& fallback) {
    const float len = glm::length(v);
    return len > 1e-20f && std::isfinite(len) ? v / len : fallback;
}

/// Some unit vector orthogonal to the unit vector n.
glm::vec3 anyOrthogonal(const glm::vec3& n) {
    const glm::vec3 axis = std::fabs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    return glm::normalize(axis - n * glm::dot(n, axis));
}

} // namespace

glm::vec4 bumpLightInObjectSpace(const Light& light, const glm::mat4& worldToObject) {
    const glm::mat4 toObject = worldToObject * light.getWorldTransform();
    if (light.getMode() == Light::OMNI || light.getMode() == Light::SPOT) {
        const glm::vec4 p = toObject * glm::vec4(0, 0, 0, 1);
        return {glm::vec3(p) / p.w, 1.0f};
    }
    // Directional lights shine along their −Z axis: towards the light is +Z.
    return {unitOr(glm::vec3(toObject * glm::vec4(0, 0, 1, 0)), glm::vec3(0, 0, 1)), 0.0f};
}

std::vector<float> computeBumpColors(const VertexStreams& s, const IndexBuffer& triangles, int coordSet,
                                     const glm::vec4& light, float defaultAlpha) {
    const auto n = static_cast<std::size_t>(s.vertexCount);
    const bool hasNormals = s.normals.size() >= n * 3;
    const bool hasTangents = s.tangents.size() >= n * 4;
    const bool hasPositions = s.positionComponents > 0 && s.positions.size() >= n * static_cast<std::size_t>(s.positionComponents);

    auto normal = [&](std::size_t v) {
        return hasNormals ? unitOr(at3(s.normals, v, 3), glm::vec3(0, 0, 1)) : glm::vec3(0, 0, 1);
    };

    // Without tangents: ∂p/∂s and ∂p/∂t per vertex from the triangles (Lengyel).
    std::vector<glm::vec3> ds, dt;
    const bool setOk = coordSet >= 0 && coordSet < VertexBuffer::MAX_TEXTURE_UNITS;
    const std::vector<float>* tc = setOk ? &s.texCoords[static_cast<std::size_t>(coordSet)] : nullptr;
    const int tcn = setOk ? s.texCoordComponents[static_cast<std::size_t>(coordSet)] : 0;
    if (!hasTangents && hasPositions && tc && tcn >= 2 && tc->size() >= n * static_cast<std::size_t>(tcn)) {
        ds.assign(n, glm::vec3(0.0f));
        dt.assign(n, glm::vec3(0.0f));
        const auto& idx = triangles.indices();
        for (std::size_t i = 0; i + 2 < idx.size(); i += 3) {
            const std::size_t a = idx[i], b = idx[i + 1], c = idx[i + 2];
            if (a >= n || b >= n || c >= n) continue;
            const glm::vec3 p0 = at3(s.positions, a, s.positionComponents);
            const glm::vec3 e1 = at3(s.positions, b, s.positionComponents) - p0;
            const glm::vec3 e2 = at3(s.positions, c, s.positionComponents) - p0;
            const auto st = [&](std::size_t v) {
                const std::size_t o = v * static_cast<std::size_t>(tcn);
                return glm::vec2((*tc)[o], (*tc)[o + 1]);
            };
            const glm::vec2 d1 = st(b) - st(a), d2 = st(c) - st(a);
            const float r = d1.x * d2.y - d2.x * d1.y;
            if (!(std::fabs(r) > 0.0f) || !std::isfinite(r)) continue; // degenerate mapping
            const glm::vec3 sdir = (e1 * d2.y - e2 * d1.y) / r;
            const glm::vec3 tdir = (e2 * d1.x - e1 * d2.x) / r;
            for (std::size_t v : {a, b, c}) {
                ds[v] += sdir;
                dt[v] += tdir;
            }
        }
    }

    std::vector<float> out(n * 4);
    for (std::size_t v = 0; v < n; ++v) {
        const glm::vec3 nv = normal(v);
        glm::vec3 t(0.0f);
        float w = 1.0f;
        if (hasTangents) {
            t = at3(s.tangents, v, 4);
            w = s.tangents[v * 4 + 3] < 0.0f ? -1.0f : 1.0f;
        } else if (!ds.empty()) {
            t = ds[v];
            w = glm::dot(glm::cross(nv, t), dt[v]) < 0.0f ? -1.0f : 1.0f;
        }
        t = unitOr(t - nv * glm::dot(nv, t), anyOrthogonal(nv));
        const glm::vec3 b = w * glm::cross(nv, t);
        glm::vec3 l = glm::vec3(light);
        if (light.w != 0.0f) l -= hasPositions ? at3(s.positions, v, s.positionComponents) : glm::vec3(0.0f);
        l = unitOr(l, nv); // a vertex at the light: lit head-on
        const glm::vec3 ts(glm::dot(l, t), glm::dot(l, b), glm::dot(l, nv));
        float* o = &out[v * 4];
        for (int k = 0; k < 3; ++k) o[k] = 0.5f * ts[k] + 0.5f;
        o[3] = s.colorComponents == 4 && s.colors.size() >= n * 4 ? s.colors[v * 4 + 3] : defaultAlpha;
    }
    return out;
}

std::size_t BumpColors::KeyHash::operator()(const Key& k) const noexcept {
    const std::size_t a = std::hash<const void*>{}(k.streams), b = std::hash<const void*>{}(k.triangles);
    return a ^ (b * 0x9E3779B97F4A7C15ull) ^ static_cast<std::size_t>(k.coordSet);
}

const std::vector<float>& BumpColors::colors(const VertexStreams& streams, const IndexBuffer& triangles,
                                             int coordSet, const glm::vec4& light, float defaultAlpha) {
    Entry& e = entries_[Key{&streams, &triangles, coordSet}];
    e.lastFrame = frame_;
    const auto owner = triangles.weak_from_this();
    const bool sameTriangles = !e.triangles.expired() && !e.triangles.owner_before(owner) &&
                               !owner.owner_before(e.triangles) && e.trianglesRevision == triangles.revision();
    if (e.computed && e.version == streams.version && sameTriangles && e.light == light &&
        e.defaultAlpha == defaultAlpha)
        return e.colors;
    e.computed = true;
    e.version = streams.version;
    e.triangles = owner;
    e.trianglesRevision = triangles.revision();
    e.light = light;
    e.defaultAlpha = defaultAlpha;
    e.colors = computeBumpColors(streams, triangles, coordSet, light, defaultAlpha);
    ++computations_;
    return e.colors;
}

void BumpColors::beginFrame() {
    std::erase_if(entries_, [this](const auto& kv) { return kv.second.lastFrame < frame_; });
    ++frame_;
}

} // namespace tessera::render
