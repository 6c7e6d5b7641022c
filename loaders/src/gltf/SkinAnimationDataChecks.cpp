// Skin and animation data checks: what the values of skin and animation accessors
// must satisfy, checked once tinygltf has loaded the buffers (after checkData, before
// the builders). GltfDataChecks does the same for every accessor and mesh primitive;
// these need to know how an accessor is used. Each refusal is at the JSON path the
// Khronos glTF-Validator reports it at:
//
//   ACCESSOR_INVALID_IBM      an inverse bind matrix whose last row is not 0 0 0 1
//                             (not affine)                    /skins/s/inverseBindMatrices
//   ACCESSOR_ANIMATION_SAMPLER_OUTPUT_NON_NORMALIZED_QUATERNION  a rotation key not of
//                             unit length (CUBICSPLINE: the values, not the tangents)
//                                                             /animations/a/channels/c/sampler
//   ACCESSOR_JOINTS_INDEX_OOB, a joint index ≥ the skin's joint count, or one used twice
//   ACCESSOR_JOINTS_INDEX_DUPLICATE  by a vertex, where its weight is not zero
//                                                             …/attributes/JOINTS_n
#include "AccessorReader.h"
#include "GltfContext.h"

#include <cmath>
#include <set>
#include <string>
#include <vector>

namespace tessera::loaders::gltf {

namespace {

/// |length − 1| above this is not a unit quaternion (glTF-Validator's unitLengthThresholdVec4).
constexpr double QUATERNION_UNIT_TOLERANCE = 0.00769;

bool hasData(const Context& ctx, int index) {
    const auto& acc = ctx.model.accessors[std::size_t(index)];
    return acc.bufferView >= 0 || acc.sparse.isSparse;
}

void inverseBindMatrices(const Context& ctx) {
    for (std::size_t s = 0; s < ctx.model.skins.size(); ++s) {
        const int ibm = ctx.model.skins[s].inverseBindMatrices;
        if (ibm < 0 || !hasData(ctx, ibm)) continue;
        const AccessorData a = readAccessor(ctx, ibm);
        for (std::size_t i = 0; i < a.count; ++i)
            for (int r = 0; r < 4; ++r) { // column-major: the last row is components 3, 7, 11, 15
                const float v = a.get(i, 4 * r + 3);
                if (v != (r == 3 ? 1.0f : 0.0f))
                    ctx.fail(Kind::Malformed, pointer("/skins", s, "inverseBindMatrices"),
                             "accessor " + std::to_string(ibm) + ": matrix " + std::to_string(i) +
                                 " has " + std::to_string(v) + " in its last row (column " + std::to_string(r) +
                                 "); an inverse bind matrix must be affine (last row 0 0 0 1)");
            }
    }
}

void rotationKeys(const Context& ctx) {
    for (std::size_t an = 0; an < ctx.model.animations.size(); ++an) {
        const auto& anim = ctx.model.animations[an];
        for (std::size_t c = 0; c < anim.channels.size(); ++c) {
            const auto& ch = anim.channels[c];
            if (ch.target_path != "rotation" || ch.sampler < 0) continue;
            const auto& sampler = anim.samplers[std::size_t(ch.sampler)];
            if (!hasData(ctx, sampler.output)) continue;
            const AccessorData a = readAccessor(ctx, sampler.output);
            if (a.components != 4) continue; // GltfValidate refused other shapes
            const bool cubic = sampler.interpolation == "CUBICSPLINE";
            for (std::size_t i = cubic ? 1 : 0; i < a.count; i += cubic ? 3 : 1) { // cubic: in-tangent, value, out-tangent
                double len2 = 0.0;
                for (int k = 0; k < 4; ++k) len2 += double(a.get(i, k)) * double(a.get(i, k));
                if (std::abs(std::sqrt(len2) - 1.0) > QUATERNION_UNIT_TOLERANCE)
                    ctx.fail(Kind::Malformed, pointer("/animations", an, "channels", c, "sampler"),
                             "accessor " + std::to_string(sampler.output) + ": rotation key " +
                                 std::to_string(cubic ? i / 3 : i) + " has length " + std::to_string(std::sqrt(len2)) +
                                 ", not a unit quaternion");
            }
        }
    }
}

void jointIndices(const Context& ctx) {
    for (const auto& node : ctx.model.nodes) {
        if (node.skin < 0 || node.mesh < 0) continue;
        const std::size_t jointCount = ctx.model.skins[std::size_t(node.skin)].joints.size();
        const auto& prims = ctx.model.meshes[std::size_t(node.mesh)].primitives;
        for (std::size_t k = 0; k < prims.size(); ++k) {
            struct Set {
                std::string name;
                AccessorData joints, weights;
            };
            std::vector<Set> sets;
            for (int n = 0;; ++n) {
                auto j = prims[k].attributes.find("JOINTS_" + std::to_string(n));
                auto w = prims[k].attributes.find("WEIGHTS_" + std::to_string(n));
                if (j == prims[k].attributes.end() || w == prims[k].attributes.end()) break;
                if (!hasData(ctx, j->second) || !hasData(ctx, w->second)) break;
                sets.push_back({j->first, readAccessor(ctx, j->second), readAccessor(ctx, w->second)});
            }
            const std::string path = pointer("/meshes", node.mesh, "primitives", k, "attributes");
            const std::size_t vertices = sets.empty() ? 0 : sets[0].joints.count;
            for (std::size_t v = 0; v < vertices; ++v) {
                std::set<float> used;
                for (const Set& s : sets) {
                    if (v >= s.joints.count || v >= s.weights.count) continue; // counts: checkData
                    for (int c = 0; c < s.joints.components && c < s.weights.components; ++c) {
                        if (s.weights.get(v, c) == 0.0f) continue;
                        const float joint = s.joints.get(v, c); // unsigned, not normalized: the index
                        if (joint >= float(jointCount))
                            ctx.fail(Kind::Malformed, pointer(path, s.name),
                                     "vertex " + std::to_string(v) + " uses joint " + std::to_string(int(joint)) +
                                         ", skin " + std::to_string(node.skin) + " has " +
                                         std::to_string(jointCount));
                        if (!used.insert(joint).second)
                            ctx.fail(Kind::Malformed, pointer(path, s.name),
                                     "vertex " + std::to_string(v) + " uses joint " + std::to_string(int(joint)) +
                                         " twice");
                    }
                }
            }
        }
    }
}

} // namespace

void checkSkinAnimationData(Context& ctx) {
    inverseBindMatrices(ctx);
    rotationKeys(ctx);
    jointIndices(ctx);
}

} // namespace tessera::loaders::gltf
