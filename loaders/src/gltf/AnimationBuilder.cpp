// AnimationBuilder: see AnimationBuilder.h. Validation of /animations, the
// keyframe sequences of each sampler, the tracks of each channel, and
// ImportResult::apply().
#include "AnimationBuilder.h"

#include "AccessorReader.h"
#include "AnimationPointer.h"
#include "JsonChecks.h"
#include "MorphBuilder.h"
#include "StoredPose.h"

#include <engine/AnimationTrack.h>
#include <engine/KeyframeSequence.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace tessera::loaders::gltf {

namespace {

bool isNodePath(const std::string& path) {
    return path == "translation" || path == "rotation" || path == "scale" || path == "weights";
}

/// Whether accessor shape `s` may be the output of a `path` channel (glTF 2.0 §5.5.3 / KHR_mesh_quantization).
bool outputAllowed(const checks::AccessorShape& s, const std::string& path) {
    const bool normInt = s.normalized && s.componentType >= 5120 && s.componentType <= 5123;
    if (path == "translation" || path == "scale") return s.type == "VEC3" && s.componentType == 5126;
    if (path == "rotation") return s.type == "VEC4" && (s.componentType == 5126 || normInt);
    return s.type == "SCALAR" && (s.componentType == 5126 || normInt); // weights
}

} // namespace

void validateAnimations(Context& ctx) {
    const json& animations = checks::root(ctx, "animations");
    const json& nodes = checks::root(ctx, "nodes");
    for (std::size_t a = 0; a < animations.size(); ++a) {
        const std::string p = pointer("/animations", a);
        if (!animations[a].is_object()) ctx.fail(Kind::Malformed, p, "must be an object");
        const json& samplers = *checks::objects(ctx, animations[a], "samplers", p, true);
        const json& channels = *checks::objects(ctx, animations[a], "channels", p, true);
        for (std::size_t s = 0; s < samplers.size(); ++s) {
            const std::string sp = pointer(p, "samplers", s);
            const std::int64_t in = checks::indexMember(ctx, samplers[s], "input", sp, "accessors", "accessor", true);
            checks::indexMember(ctx, samplers[s], "output", sp, "accessors", "accessor", true);
            const auto shape = checks::accessorShape(ctx, in);
            if (shape.type != "SCALAR" || shape.componentType != 5126)
                ctx.fail(Kind::Malformed, sp + "/input", "accessor " + std::to_string(in) + " is not SCALAR FLOAT");
            const json& input = checks::root(ctx, "accessors")[std::size_t(in)];
            if (!input.contains("min") || !input.contains("max"))
                ctx.fail(Kind::Malformed, sp + "/input",
                         "accessor " + std::to_string(in) + " has no min and max, which an animation input must have");
            if (samplers[s].contains("interpolation") && samplers[s]["interpolation"] == "CUBICSPLINE" &&
                shape.count < 2)
                ctx.fail(Kind::Malformed, sp + "/input",
                         "accessor " + std::to_string(in) + " has " + std::to_string(shape.count) +
                             " key, CUBICSPLINE needs at least 2");
            if (const json* i = checks::member(samplers[s], "interpolation")) {
                if (!i->is_string()) ctx.fail(Kind::Malformed, sp + "/interpolation", "must be a string");
                const std::string v = i->get<std::string>();
                if (v != "LINEAR" && v != "STEP" && v != "CUBICSPLINE")
                    ctx.fail(Kind::Malformed, sp + "/interpolation", "invalid interpolation '" + v + "'");
            }
        }
        std::map<std::pair<std::int64_t, std::string>, std::size_t> animated; // (node, path) → first channel
        for (std::size_t c = 0; c < channels.size(); ++c) {
            const std::string cp = pointer(p, "channels", c);
            const json* sv = checks::member(channels[c], "sampler");
            if (!sv) ctx.fail(Kind::Malformed, cp + "/sampler", "required property is missing");
            const std::size_t si = std::size_t(checks::index(ctx, *sv, cp + "/sampler", samplers.size(), "sampler"));
            const json* target = checks::member(channels[c], "target");
            if (!target) ctx.fail(Kind::Malformed, cp + "/target", "required property is missing");
            if (!target->is_object()) ctx.fail(Kind::Malformed, cp + "/target", "must be an object");
            const std::string tp = cp + "/target";
            const json* path = checks::member(*target, "path");
            if (!path) ctx.fail(Kind::Malformed, tp + "/path", "required property is missing");
            if (!path->is_string()) ctx.fail(Kind::Malformed, tp + "/path", "must be a string");
            const std::string name = path->get<std::string>();
            const std::int64_t node = checks::indexMember(ctx, *target, "node", tp, "nodes", "node", false);
            if (name != "pointer" && target->contains("extensions") &&
                (*target)["extensions"].contains("KHR_animation_pointer"))
                ctx.fail(Kind::Malformed, tp + "/extensions/KHR_animation_pointer",
                         "the target path must be \"pointer\" with this extension, not '" + name + "'");
            if (name == "pointer") { // KHR_animation_pointer (AnimationPointer.cpp)
                validatePointerChannel(ctx, channels[c], cp, samplers[si], pointer(p, "samplers", si));
                continue;
            }
            if (!isNodePath(name) || node < 0) continue; // reported (or ignored) when building
            // One channel per node property (ANIMATION_DUPLICATE_TARGETS), reported at the
            // first one as the validator does; glTF never animates a node's matrix
            // (ANIMATION_CHANNEL_TARGET_NODE_MATRIX).
            if (auto [it, fresh] = animated.emplace(std::make_pair(node, name), c); !fresh)
                ctx.fail(Kind::Malformed, pointer(p, "channels", it->second, "target"),
                         "channel " + std::to_string(c) + " animates the same node " + std::to_string(node) + " " +
                             name);
            if (name != "weights" && nodes[std::size_t(node)].contains("matrix"))
                ctx.fail(Kind::Malformed, tp,
                         "node " + std::to_string(node) + " has a matrix; a channel may not animate its " + name);

            std::size_t perKey = 1;
            if (name == "weights") {
                const json& n = nodes[std::size_t(node)];
                const std::size_t targets = n.contains("mesh") ? morphTargetCount(ctx, n["mesh"].get<int>()) : 0;
                if (targets == 0)
                    ctx.fail(Kind::Malformed, tp + "/node",
                             "node " + std::to_string(node) + " has no morph targets to animate");
                perKey = targets;
            }
            const json& sampler = samplers[si];
            const bool cubic = sampler.contains("interpolation") && sampler["interpolation"] == "CUBICSPLINE";
            const std::int64_t in = sampler["input"].get<std::int64_t>(), out = sampler["output"].get<std::int64_t>();
            const auto outShape = checks::accessorShape(ctx, out);
            const std::string sp = pointer(p, "samplers", si);
            if (!outputAllowed(outShape, name))
                ctx.fail(Kind::Malformed, sp + "/output",
                         "accessor " + std::to_string(out) + " has a type or componentType a " + name +
                             " channel does not allow (channel " + std::to_string(c) + ")");
            const std::int64_t expected = checks::accessorShape(ctx, in).count * std::int64_t(perKey) * (cubic ? 3 : 1);
            if (outShape.count != expected)
                ctx.fail(Kind::Malformed, sp + "/output",
                         "accessor " + std::to_string(out) + " has " + std::to_string(outShape.count) +
                             " elements, channel " + std::to_string(c) + " needs " + std::to_string(expected) +
                             " (input count " + std::to_string(checks::accessorShape(ctx, in).count) +
                             (cubic ? " × 3 for CUBICSPLINE" : "") +
                             (name == "weights" ? " × " + std::to_string(perKey) + " morph targets" : "") + ")");
        }
    }
}

namespace {

class Builder {
public:
    Builder(Context& c, const SceneObjects& o) : ctx(c), objects(o) {}

    ImportResult::Animation build(int index) {
        const auto& anim = ctx.model.animations[std::size_t(index)];
        animation = index;
        base = pointer("/animations", index);
        ImportResult::Animation out;
        out.name = anim.name;
        // The latest time decides the tick: 1 µs unless that overflows an int.
        double last = 0.0;
        std::set<int> noData; // samplers whose input has no bufferView: all zeros, no keys
        for (std::size_t s = 0; s < anim.samplers.size(); ++s) {
            // From the raw JSON: tinygltf's Accessor leaves sparse.count uninitialised
            // when there is no sparse object.
            const json& input = ctx.doc["accessors"][std::size_t(anim.samplers[s].input)];
            if (!input.contains("bufferView") && !input.contains("sparse")) {
                ctx.warn(pointer(base, "samplers", s, "input"),
                         "accessor " + std::to_string(anim.samplers[s].input) +
                             " has no data (all its times are 0); the channels using this sampler are ignored");
                noData.insert(int(s));
                continue;
            }
            const auto& t = times(int(s), anim.samplers[s].input);
            if (!t.empty()) last = std::max(last, double(t.back()));
        }
        double tps = 1.0e6;
        while (tps > 1.0 && last * tps > 2.0e9) tps /= 10.0;
        if (last * tps > 2.0e9)
            ctx.fail(Kind::LimitExceeded, base, "keyframe time " + std::to_string(last) + " s is too large");
        ticksPerSecond = tps;
        out.duration = float(last);
        out.ticksPerSecond = float(tps);
        out.controller = std::make_shared<AnimationController>();
        out.controller->setName(anim.name);
        out.controller->setWeight(0.0f);
        out.controller->setSpeed(float(tps / 1000.0), 0);

        std::set<std::pair<int, std::string>> seen;
        std::map<std::pair<int, int>, Ref<KeyframeSequence>> sequences; // (sampler, property)
        for (std::size_t c = 0; c < anim.channels.size(); ++c) {
            const auto& ch = anim.channels[c];
            const std::string cp = pointer(base, "channels", c);
            const std::string& path = ch.target_path;
            if (!isNodePath(path)) {
                ctx.warn(cp + "/target/path", "animation target path '" + path + "' is not supported; ignored");
                continue;
            }
            if (ch.target_node < 0) continue; // glTF: a channel without a node is ignored
            if (noData.count(ch.sampler)) continue;
            if (!seen.insert({ch.target_node, path}).second) {
                ctx.warn(cp, "a second channel for node " + std::to_string(ch.target_node) + " " + path +
                                 " in the same animation; ignored");
                continue;
            }
            const std::size_t node = std::size_t(ch.target_node);
            int property = AnimationTrack::TRANSLATION;
            std::vector<Object3D*> targets;
            if (path == "weights") {
                property = AnimationTrack::MORPH_WEIGHTS;
                for (MorphingMesh* m : objects.morphs[node]) targets.push_back(m);
            } else {
                property = path == "translation" ? AnimationTrack::TRANSLATION
                           : path == "rotation"  ? AnimationTrack::ORIENTATION
                                                 : AnimationTrack::SCALE;
                if (objects.hasMatrix[node]) {
                    ctx.warn(cp + "/target/node", "node " + std::to_string(node) +
                                                      " has a matrix, which glTF does not animate; ignored");
                    continue;
                }
                for (Group* g : objects.nodes[node]) targets.push_back(g);
            }
            if (targets.empty()) continue; // not in the imported scene (or drawn without morphing)
            auto& seq = sequences[{ch.sampler, property}];
            if (!seq) seq = sequence(ch.sampler, property, node);
            auto track = std::make_shared<AnimationTrack>(seq, property);
            track->setController(out.controller);
            for (Object3D* t : targets) t->addAnimationTrack(track);
        }
        // KHR_animation_pointer channels, from the raw JSON: tinygltf drops channels
        // without a target node. After the plain ones, which win a repeated property.
        const json& rawChannels = ctx.doc["animations"][std::size_t(index)]["channels"];
        for (std::size_t c = 0; c < rawChannels.size(); ++c)
            if (const json& target = rawChannels[c]["target"];
                target["path"] == "pointer" && target.contains("extensions") &&
                target["extensions"].contains("KHR_animation_pointer") &&
                !noData.count(rawChannels[c]["sampler"].get<int>()))
                addPointerChannel(int(c), pointer(base, "channels", c), out.controller, seen);
        return out;
    }

private:
    Context& ctx;
    const SceneObjects& objects;

    /// A KHR_animation_pointer channel: a track per binding, its own sequence each
    /// (the value maps differ), skipped when its property is already animated.
    void addPointerChannel(int c, const std::string& cp, const Ref<AnimationController>& controller,
                           std::set<std::pair<int, std::string>>& seen) {
        const json& channel = ctx.doc["animations"][std::size_t(animation)]["channels"][std::size_t(c)];
        PointerChannel pc = pointerChannel(ctx, objects, channel, cp);
        if (pc.bindings.empty()) return;
        if (!seen.insert(pc.key).second) {
            ctx.warn(cp, pc.key.first >= 0 ? "a second channel for node " + std::to_string(pc.key.first) + " " +
                                                 pc.key.second + " in the same animation; ignored"
                                           : "a second channel for '" + pc.key.second +
                                                 "' in the same animation; ignored");
            return;
        }
        const int sampler = channel["sampler"].get<int>();
        for (const PointerBinding& b : pc.bindings) {
            auto track = std::make_shared<AnimationTrack>(
                sequence(sampler, b.property, std::size_t(std::max(b.node, 0)), &b.map), b.property);
            track->setController(controller);
            for (Object3D* t : b.targets) t->addAnimationTrack(track);
        }
    }

    int animation = 0;
    std::string base;
    double ticksPerSecond = 1.0e6;
    std::map<int, std::vector<float>> times_; // sampler → its validated input

    const std::vector<float>& times(int sampler, int accessor) {
        if (auto it = times_.find(sampler); it != times_.end()) return it->second;
        const AccessorData a = readAccessor(ctx, accessor);
        std::vector<float> t(a.count);
        const std::string ip = pointer(base, "samplers", sampler, "input");
        for (std::size_t i = 0; i < a.count; ++i) {
            t[i] = a.get(i, 0);
            if (!std::isfinite(t[i]) || t[i] < 0.0f)
                ctx.fail(Kind::Malformed, ip,
                         "accessor " + std::to_string(accessor) + ": time " + std::to_string(t[i]) + " (element " +
                             std::to_string(i) + ") is not a finite number ≥ 0");
            if (i > 0 && !(t[i] > t[i - 1]))
                ctx.fail(Kind::Malformed, ip,
                         "accessor " + std::to_string(accessor) + ": time " + std::to_string(t[i]) + " (element " +
                             std::to_string(i) + ") is not greater than the previous " + std::to_string(t[i - 1]) +
                             " (times must increase strictly)");
        }
        return times_.emplace(sampler, std::move(t)).first->second;
    }

    /// The keyframes of sampler `samplerIndex` for `property`; `map` (pointer
    /// channels) picks and scales components: value · scale + offset, tangents · scale.
    Ref<KeyframeSequence> sequence(int samplerIndex, int property, std::size_t node, const ValueMap* map = nullptr) {
        const auto& anim = ctx.model.animations[std::size_t(animation)];
        const auto& sampler = anim.samplers[std::size_t(samplerIndex)];
        const std::vector<float>& t = times(samplerIndex, sampler.input);
        const AccessorData out = readAccessor(ctx, sampler.output);
        const bool cubic = sampler.interpolation == "CUBICSPLINE";
        const bool step = sampler.interpolation == "STEP";
        const bool rotation = property == AnimationTrack::ORIENTATION;
        int components = out.components;
        if (property == AnimationTrack::MORPH_WEIGHTS)
            components = int(morphTargetCount(ctx, ctx.model.nodes[node].mesh));
        else if (map && map->count > 0)
            components = map->count;
        const int first = map ? map->first : 0;
        const auto mode = cubic ? KeyframeSequence::CUBICSPLINE
                          : step ? KeyframeSequence::STEP
                                 : (rotation ? KeyframeSequence::SLERP : KeyframeSequence::LINEAR);
        const int keys = int(t.size());
        auto seq = std::make_shared<KeyframeSequence>(keys, components, mode);
        // Value component c of key k, element e (0 in-tangent, 1 value, 2 out-tangent for CUBICSPLINE).
        const std::size_t per = property == AnimationTrack::MORPH_WEIGHTS // weights: the targets
                                    ? std::size_t(components) / std::size_t(out.components)
                                    : 1;
        auto get = [&](int k, int e, int c) {
            const std::size_t element = (std::size_t(k) * (cubic ? 3 : 1) + std::size_t(e)) * per;
            return out.components == 1 ? out.get(element + std::size_t(c), 0) : out.get(element, first + c);
        };
        auto value = [&](int k, int e, int c) {
            const float raw = get(k, e, c);
            if (!map) return raw;
            if (map->boolean) return raw != 0.0f ? 1.0f : 0.0f;
            return raw * map->scale[c] + map->offset[c];
        };
        auto tangent = [&](int k, int e, int c) { return map ? get(k, e, c) * map->scale[c] : get(k, e, c); };
        const std::size_t nc = std::size_t(components);
        std::vector<float> v(nc), in(nc), outT(nc), previous;
        int lastTick = 0;
        for (int k = 0; k < keys; ++k) {
            for (int c = 0; c < components; ++c) v[std::size_t(c)] = value(k, cubic ? 1 : 0, c);
            if (rotation && mode == KeyframeSequence::SLERP && !previous.empty()) {
                float dot = 0.0f;
                for (int c = 0; c < 4; ++c) dot += v[std::size_t(c)] * previous[std::size_t(c)];
                if (dot < 0.0f)
                    for (float& x : v) x = -x; // the same rotation, on the shorter arc
            }
            const int tick = int(std::llround(double(t[std::size_t(k)]) * ticksPerSecond));
            seq->setKeyframe(k, tick, v);
            lastTick = tick;
            previous = v;
            if (cubic) {
                // glTF's tangents are per second; the sequence's per tick.
                for (int c = 0; c < components; ++c) {
                    in[std::size_t(c)] = float(double(tangent(k, 0, c)) / ticksPerSecond);
                    outT[std::size_t(c)] = float(double(tangent(k, 2, c)) / ticksPerSecond);
                }
                seq->setTangents(k, in, outT);
            }
        }
        seq->setDuration(std::max(lastTick, 1));
        return seq;
    }
};

} // namespace

std::vector<ImportResult::Animation> buildAnimations(Context& ctx, const SceneObjects& objects) {
    std::vector<ImportResult::Animation> out;
    for (std::size_t a = 0; a < ctx.model.animations.size(); ++a) {
        Builder b(ctx, objects);
        out.push_back(b.build(int(a)));
    }
    return out;
}

} // namespace tessera::loaders::gltf

namespace tessera::loaders {

void ImportResult::apply(std::size_t index, float seconds) {
    if (index >= animations.size())
        raiseError(ErrorCode::IndexOutOfBounds, "ImportResult::apply(): animation " + std::to_string(index) +
                                                    " does not exist (the file has " +
                                                    std::to_string(animations.size()) + ")");
    if (!std::isfinite(seconds))
        raiseError(ErrorCode::IllegalArgument,
                   "ImportResult::apply(): time " + std::to_string(seconds) + " s is not finite");
    if (storedPose) storedPose->restore(); // pure: the same pose whatever was applied before
    for (std::size_t i = 0; i < animations.size(); ++i) animations[i].controller->setWeight(i == index ? 1.0f : 0.0f);
    const Animation& a = animations[index];
    a.controller->setPosition(float(double(seconds) * double(a.ticksPerSecond)), 0);
    world->animate(0);
}

} // namespace tessera::loaders
