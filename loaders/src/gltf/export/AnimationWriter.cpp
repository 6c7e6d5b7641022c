// Animations: the AnimationTracks on the written nodes → glTF animations, one per
// AnimationController (glTF's animation is a set of channels on one timeline, as
// the tracks of one controller are). What glTF can say is written exactly; what it
// cannot is refused by name rather than approximated:
// * properties: a node's TRANSLATION, ORIENTATION and SCALE (a 1-component SCALE
//   as three equal ones; not on a node with a generic matrix, as glTF animates TRS
//   only, nor on the World itself) and a MorphingMesh's MORPH_WEIGHTS (one weight
//   per target; the channel targets the node the mesh is written on);
// * interpolation: STEP → STEP, LINEAR → LINEAR (not for ORIENTATION: M3G's is a
//   normalised lerp, glTF's a slerp), SLERP → LINEAR on rotation (glTF's slerp
//   takes the shorter arc, so consecutive keys must not be more than 180° apart),
//   CUBICSPLINE → CUBICSPLINE (tangents per second); SPLINE and SQUAD have no glTF
//   counterpart;
// * the sequence's valid keyframes, in their (possibly wrapping) order, under
//   CONSTANT repeat (glTF holds the first and last values, as CONSTANT does; LOOP
//   has no counterpart); controllers always active (no active interval);
// * time: ticks / ticksPerSecond seconds for the controllers ExportOptions lists
//   (what importGltf() made), each time the float that reads back as the same
//   tick; other controllers place keyframe tick k at world time
//   refWorld + (k − refSequence) / speed milliseconds, so speed must be > 0 and
//   no key may fall before world time 0.
// A controller's weight is not written: a glTF animation plays at full weight
// (importGltf() imports it with weight 0 and apply() gives it 1). A track without
// a controller does nothing in M3G and is not written.
#include "ExportState.h"

#include <engine/AnimationController.h>
#include <engine/AnimationTrack.h>
#include <engine/KeyframeSequence.h>
#include <engine/MorphingMesh.h>
#include <engine/World.h>

#include <algorithm>
#include <cmath>

namespace tessera::loaders::gltf::exporter {

namespace {

using P = AnimationTrack::Property;

const char* pathOf(int property) {
    switch (property) {
    case P::TRANSLATION: return "translation";
    case P::ORIENTATION: return "rotation";
    case P::SCALE: return "scale";
    case P::MORPH_WEIGHTS: return "weights";
    default: return nullptr;
    }
}

/// How a controller's sequence ticks become glTF seconds.
struct Timeline {
    const AnimationController* controller = nullptr;
    bool fixed = false;         ///< ticks / ticksPerSecond, from ExportOptions
    double ticksPerSecond = 0;  ///< also what tangents per tick are multiplied by
    double refWorld = 0, refSequence = 0, speed = 1;

    /// The float time for `tick`; for a fixed timeline the one nearest tick / tps for
    /// which the importer's llround(t · tps) gives `tick` back, when there is one.
    float seconds(int tick) const {
        if (!fixed) return float((refWorld + (double(tick) - refSequence) / speed) / 1000.0);
        float t = float(double(tick) / ticksPerSecond);
        for (int step = 0; step < 4 && std::llround(double(t) * ticksPerSecond) != tick; ++step)
            t = std::nextafter(t, std::llround(double(t) * ticksPerSecond) < tick ? INFINITY : -INFINITY);
        return t;
    }
};

struct Channel {
    int node; ///< the glTF node: a folded MorphingMesh's is its parent's
    const Node* object;
    const AnimationTrack* track;
};

struct Animation {
    Timeline timeline;
    std::vector<Channel> channels;
};

class Writer {
public:
    Writer(State& state, const World& w) : s(state), world(w) {}

    void run() {
        for (const auto& t : s.options.animations) {
            if (!t.controller || findAnimation(t.controller)) continue;
            if (!(t.ticksPerSecond > 0.0f) || !std::isfinite(t.ticksPerSecond))
                s.fail(describe(*t.controller) + ": ticksPerSecond " + std::to_string(t.ticksPerSecond) +
                       " in ExportOptions is not a positive number");
            Animation a;
            a.timeline.controller = t.controller;
            a.timeline.fixed = true;
            a.timeline.ticksPerSecond = double(t.ticksPerSecond);
            animations.push_back(a);
        }
        collect(world);
        json out = json::array();
        for (const Animation& a : animations)
            if (!a.channels.empty()) out.push_back(write(a));
        if (!out.empty()) s.doc["animations"] = std::move(out);
    }

private:
    State& s;
    const World& world;
    std::vector<Animation> animations;
    std::set<const Object3D*> seen;

    Animation* findAnimation(const AnimationController* c) {
        for (Animation& a : animations)
            if (a.timeline.controller == c) return &a;
        return nullptr;
    }

    /// Every object reachable from the world (not through omitted nodes), depth first
    /// in reference order: its tracks become channels of their controller's animation,
    /// or are refused. A loop over an explicit stack: the importer accepts hierarchies
    /// 1024 deep (and more when asked), too deep for a recursion through references.
    void collect(const Object3D& root) {
        std::vector<const Object3D*> pending{&root};
        while (!pending.empty()) {
            const Object3D& o = *pending.back();
            pending.pop_back();
            if (!seen.insert(&o).second) continue;
            const auto* node = dynamic_cast<const Node*>(&o);
            if (node && s.omit.count(node)) continue;
            collectTracks(o, node);
            const std::vector<Object3D*> refs = o.getReferences();
            for (auto r = refs.rbegin(); r != refs.rend(); ++r)
                if (*r) pending.push_back(*r);
        }
    }

    void collectTracks(const Object3D& o, const Node* node) {
        for (int i = 0; i < o.getAnimationTrackCount(); ++i) {
            const AnimationTrack& track = *o.getAnimationTrack(i);
            if (!track.getController()) continue;
            const int property = track.getTargetProperty();
            const std::string what = describe(o) + " has an animation track on " +
                                     AnimationTrack::propertyName(property);
            const auto* morph = dynamic_cast<const MorphingMesh*>(node);
            if (!node || !pathOf(property) || (property == P::MORPH_WEIGHTS && !morph))
                s.fail(what + "; the exporter writes the translation, orientation and scale of nodes and the "
                              "weights of MorphingMeshes only");
            if (&o == &world) s.fail(what + "; glTF cannot animate the World itself (its scene)");
            if (!s.nodeIndex.count(node)) s.fail(what + " but is not in the written tree");
            if (property != P::MORPH_WEIGHTS && node->getTransform() != glm::mat4(1.0f))
                s.fail(what + " and a generic matrix; glTF animates only nodes without a matrix");
            if (property == P::MORPH_WEIGHTS &&
                track.getKeyframeSequence()->getComponentCount() != morph->getMorphTargetCount())
                s.fail(what + " of " + std::to_string(track.getKeyframeSequence()->getComponentCount()) +
                       " components for " + std::to_string(morph->getMorphTargetCount()) + " morph targets");
            Animation& a = animationOf(*track.getController(), what);
            const int target = s.nodeIndex.at(node);
            bool written = false; // the MorphingMeshes folded into one node share their weight tracks
            for (const Channel& c : a.channels)
                if (c.node == target && c.track->getTargetProperty() == property) {
                    if (c.track != &track)
                        s.fail(what + " twice under " + describe(*track.getController()) +
                               "; a glTF animation has one channel per node and property");
                    written = true;
                }
            if (!written) a.channels.push_back({target, node, &track});
        }
    }

    Animation& animationOf(const AnimationController& c, const std::string& what) {
        if (Animation* a = findAnimation(&c)) return *a;
        const std::string who = what + " under " + describe(c);
        if (c.getActiveIntervalStart() != c.getActiveIntervalEnd())
            s.fail(who + ", which has an active interval; glTF animations have none");
        if (!(c.getSpeed() > 0.0f) || !std::isfinite(c.getSpeed()))
            s.fail(who + ", whose speed " + std::to_string(c.getSpeed()) + " is not > 0; glTF time runs forward");
        Animation a;
        a.timeline.controller = &c;
        a.timeline.refWorld = double(c.getRefWorldTime());
        a.timeline.refSequence = double(c.getPosition(c.getRefWorldTime()));
        a.timeline.speed = double(c.getSpeed());
        a.timeline.ticksPerSecond = double(c.getSpeed()) * 1000.0; // ticks per ms → per second
        animations.push_back(a);
        return animations.back();
    }

    json write(const Animation& a) {
        json anim = json::object();
        if (!a.timeline.controller->getName().empty()) anim["name"] = a.timeline.controller->getName();
        json samplers = json::array(), channels = json::array();
        std::map<std::pair<const KeyframeSequence*, int>, int> samplerOf; // (sequence, property) → sampler
        for (const Channel& c : a.channels) {
            const KeyframeSequence& seq = *c.track->getKeyframeSequence();
            const int property = c.track->getTargetProperty();
            auto [it, added] = samplerOf.emplace(std::make_pair(&seq, property), int(samplers.size()));
            if (added) samplers.push_back(sampler(a.timeline, seq, property, describe(*c.object)));
            channels.push_back(
                {{"sampler", it->second}, {"target", {{"node", c.node}, {"path", pathOf(property)}}}});
        }
        anim["samplers"] = std::move(samplers);
        anim["channels"] = std::move(channels);
        return anim;
    }

    json sampler(const Timeline& t, const KeyframeSequence& seq, int property, const std::string& node) {
        const std::string who = describe(seq) + " (" + AnimationTrack::propertyName(property) + " of " + node + ")";
        try {
            seq.checkValid("exportGltf()");
        } catch (const tessera::Error& e) {
            s.fail(who + ": " + e.what());
        }
        if (seq.getRepeatMode() == KeyframeSequence::LOOP)
            s.fail(who + " repeats (LOOP); glTF animations hold their last value, as CONSTANT does");
        const auto mode = seq.getInterpolationType();
        const char* interpolation = nullptr;
        switch (mode) {
        case KeyframeSequence::STEP: interpolation = "STEP"; break;
        case KeyframeSequence::LINEAR:
            if (property == P::ORIENTATION)
                s.fail(who + " is LINEAR, M3G's normalised lerp of quaternions; glTF interpolates rotations "
                             "with slerp (use SLERP)");
            interpolation = "LINEAR";
            break;
        case KeyframeSequence::SLERP: interpolation = "LINEAR"; break; // glTF's rotation LINEAR is a slerp
        case KeyframeSequence::CUBICSPLINE: interpolation = "CUBICSPLINE"; break;
        default:
            s.fail(who + " is " + (mode == KeyframeSequence::SPLINE ? "SPLINE" : "SQUAD") +
                   ", which glTF has no interpolation for");
        }

        // The valid keyframes in the order sampling uses them (wrapping past the end).
        std::vector<int> keys;
        for (int k = seq.getValidRangeFirst();; k = (k + 1) % seq.getKeyframeCount()) {
            keys.push_back(k);
            if (k == seq.getValidRangeLast()) break;
        }
        const bool cubic = mode == KeyframeSequence::CUBICSPLINE && keys.size() > 1;
        if (mode == KeyframeSequence::CUBICSPLINE && !cubic) interpolation = "STEP"; // one key: a constant
        const int n = seq.getComponentCount();
        const int width = property == P::SCALE ? 3 : n; // a uniform scale as three
        const std::size_t nc = std::size_t(n);
        std::vector<float> times, values, v(nc), in(nc), out(nc), previous;
        auto put = [&](const std::vector<float>& x, double factor) {
            for (int c = 0; c < width; ++c) values.push_back(float(double(x[std::size_t(c % n)]) * factor));
        };
        for (std::size_t i = 0; i < keys.size(); ++i) {
            const int tick = seq.getKeyframe(keys[i], v);
            const float time = t.seconds(tick);
            const std::string at = who + ": keyframe " + std::to_string(keys[i]);
            if (!(time >= 0.0f))
                s.fail(at + " is at " + std::to_string(time) + " s of world time; glTF times start at 0");
            if (!times.empty() && !(time > times.back()))
                s.fail(at + " falls on the glTF time of the keyframe before it (" + std::to_string(time) + " s)");
            times.push_back(time);
            if (property == P::ORIENTATION) {
                float len = 0.0f, dot = 0.0f;
                for (int c = 0; c < 4; ++c) len += v[std::size_t(c)] * v[std::size_t(c)];
                if (!(len > 0.0f)) s.fail(at + " is a zero quaternion");
                if (mode == KeyframeSequence::SLERP && !previous.empty()) {
                    for (int c = 0; c < 4; ++c) dot += v[std::size_t(c)] * previous[std::size_t(c)];
                    if (dot < 0.0f)
                        s.fail(at + " is more than 180° from the one before; M3G's slerp takes the longer arc "
                                    "there, glTF's the shorter");
                }
                previous = v;
                // glTF wants unit quaternions; the engine normalises what it applies.
                if (!cubic) for (float& x : v) x /= std::sqrt(len);
            }
            if (cubic) {
                seq.getTangents(keys[i], in, out);
                put(in, t.ticksPerSecond); // per tick → per second
                put(v, 1.0);
                put(out, t.ticksPerSecond);
            } else {
                put(v, 1.0);
            }
        }
        for (float x : values)
            if (!std::isfinite(x)) s.fail(who + ": a value or tangent is not finite");
        const int input = writeFloatAccessor(s, times, 1, true, 0);
        // Weights: one scalar per target and keyframe element (glTF's layout).
        const int output = writeFloatAccessor(s, values, property == P::MORPH_WEIGHTS ? 1 : width, false, 0);
        return {{"input", input}, {"output", output}, {"interpolation", interpolation}};
    }
};

} // namespace

void writeAnimations(State& s, const World& world) { Writer(s, world).run(); }

} // namespace tessera::loaders::gltf::exporter
