// An engine-built animated scene for the exporter's tests (GltfExportAnimationTest,
// and the validator run in GltfExportTest): every interpolation glTF can carry, on
// two controllers with different timelines.
//   "walk" (speed 1, reference (0, 0): a tick is a millisecond) drives Group "body":
//     TRANSLATION LINEAR, keys at 0, 250, 1000 ms;
//     ORIENTATION SLERP, keys at 0, 500, 900 ms (each < 180° from the one before);
//     SCALE STEP, one component (uniform), keys at 100, 400, 700 ms;
//     and Group "wrap": TRANSLATION LINEAR over 4 keys whose valid range 2 → 0
//     wraps (key 2 at 0 ms, 3 at 300, 0 at 600), key 1 outside it.
//     and MorphingMesh "blob" (body's first child; positions with scale 0.5 and a
//     bias, two targets moving positions and normals): MORPH_WEIGHTS LINEAR, keys
//     at 0, 500, 800 ms.
//   "bounce" (speed 2 ticks per ms, position 0 at world time 100 ms) drives Mesh
//     "spinner", a direct child of the world: TRANSLATION CUBICSPLINE with
//     tangents, keys at ticks 0, 400, 1000 (world 100, 300, 600 ms).
#pragma once

#include <engine/AnimationController.h>
#include <engine/AnimationTrack.h>
#include <engine/Appearance.h>
#include <engine/Group.h>
#include <engine/IndexBuffer.h>
#include <engine/KeyframeSequence.h>
#include <engine/Mesh.h>
#include <engine/MorphingMesh.h>
#include <engine/VertexArray.h>
#include <engine/VertexBuffer.h>
#include <engine/World.h>

#include <glm/gtc/quaternion.hpp>

#include <initializer_list>
#include <vector>

namespace loaders_test {

struct AnimatedScene {
    tessera::Ref<tessera::World> world = std::make_shared<tessera::World>();
    tessera::Ref<tessera::AnimationController> walk = std::make_shared<tessera::AnimationController>();
    tessera::Ref<tessera::AnimationController> bounce = std::make_shared<tessera::AnimationController>();
    tessera::Ref<tessera::Group> body = std::make_shared<tessera::Group>();
    tessera::Ref<tessera::Group> wrap = std::make_shared<tessera::Group>();
    tessera::Ref<tessera::Mesh> spinner;
    tessera::Ref<tessera::MorphingMesh> blob;

    static tessera::Ref<tessera::Mesh> triangle(const char* name) {
        using namespace tessera;
        auto pos = std::make_shared<VertexArray>(3, 3, VertexArray::FLOAT);
        const float p[] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
        pos->set(0, 3, std::span<const float>(p));
        auto vb = std::make_shared<VertexBuffer>();
        vb->setPositions(pos, 1.0f, glm::vec3(0.0f));
        auto ib = std::make_shared<IndexBuffer>(std::vector<std::uint32_t>{0, 1, 2});
        auto mesh = std::make_shared<Mesh>(vb, std::vector<Ref<IndexBuffer>>{ib},
                                           std::vector<Ref<Appearance>>{std::make_shared<Appearance>()});
        mesh->setName(name);
        return mesh;
    }

    using Keys = std::initializer_list<std::pair<int, std::vector<float>>>;
    static tessera::Ref<tessera::KeyframeSequence> sequence(tessera::KeyframeSequence::Interpolation mode, int components,
                                                            Keys keys, int duration) {
        auto s = std::make_shared<tessera::KeyframeSequence>(int(keys.size()), components, mode);
        int k = 0;
        for (const auto& [time, value] : keys) s->setKeyframe(k++, time, value);
        s->setDuration(duration);
        return s;
    }
    void track(tessera::Object3D& target, tessera::Ref<tessera::KeyframeSequence> s, int property,
               const tessera::Ref<tessera::AnimationController>& controller) {
        auto t = std::make_shared<tessera::AnimationTrack>(std::move(s), property);
        t->setController(controller);
        target.addAnimationTrack(t);
    }

    AnimatedScene() {
        using namespace tessera;
        using KS = KeyframeSequence;
        walk->setName("walk");
        bounce->setName("bounce");
        bounce->setSpeed(2.0f, 0);
        bounce->setPosition(0.0f, 100);

        body->setName("body");
        body->setTranslation(glm::vec3(1, 2, 3));
        world->addChild(body);
        track(*body, sequence(KS::LINEAR, 3, {{0, {0, 0, 0}}, {250, {1, 2, 3}}, {1000, {-4, 0.5f, 2}}}, 1000),
              AnimationTrack::TRANSLATION, walk);
        const glm::quat q1 = glm::angleAxis(glm::radians(120.0f), glm::normalize(glm::vec3(0, 1, 0.2f)));
        const glm::quat q2 = q1 * glm::angleAxis(glm::radians(170.0f), glm::vec3(1, 0, 0));
        track(*body,
              sequence(KS::SLERP, 4, {{0, {0, 0, 0, 1}}, {500, {q1.x, q1.y, q1.z, q1.w}}, {900, {q2.x, q2.y, q2.z, q2.w}}},
                       900),
              AnimationTrack::ORIENTATION, walk);
        track(*body, sequence(KS::STEP, 1, {{100, {1}}, {400, {2.5f}}, {700, {0.5f}}}, 800), AnimationTrack::SCALE,
              walk);

        auto array = [](std::vector<float> v) {
            auto a = std::make_shared<VertexArray>(3, 3, VertexArray::FLOAT);
            a->set(0, 3, std::span<const float>(v));
            return a;
        };
        auto base = std::make_shared<VertexBuffer>();
        base->setPositions(array({0, 0, 0, 2, 0, 0, 0, 2, 0}), 0.5f, glm::vec3(0, 0, 1));
        base->setNormals(array({0, 0, 1, 0, 0, 1, 0, 0, 1}));
        std::vector<Ref<VertexBuffer>> targets;
        for (const auto& [p, n] : {std::pair{std::vector<float>{0, 0, 2, 2, 0, 0, 0, 2, 0}, std::vector<float>{0, 0, 1, 0, 0, 1, 0, 0, 1}},
                                   std::pair{std::vector<float>{-1, 0, 0, 3, 1, 0, 0, 4, 0}, std::vector<float>{0, 1, 0, 0, 0, 1, 1, 0, 0}}}) {
            auto t = std::make_shared<VertexBuffer>();
            t->setPositions(array(p), 1.0f, glm::vec3(0.0f)); // a target's own scale and bias are ignored
            t->setNormals(array(n));
            targets.push_back(t);
        }
        blob = std::make_shared<MorphingMesh>(base, targets,
                                              std::vector<Ref<IndexBuffer>>{std::make_shared<IndexBuffer>(
                                                  std::vector<std::uint32_t>{0, 1, 2})},
                                              std::vector<Ref<Appearance>>{std::make_shared<Appearance>()});
        blob->setName("blob");
        const float weights[] = {0.25f, 0.0f};
        blob->setWeights(weights);
        body->addChild(blob);             // first: folded into body's node, with its weight track
        body->addChild(triangle("tri")); // a plain Mesh after a morphing one: a node of its own
        track(*blob, sequence(KS::LINEAR, 2, {{0, {0, 0}}, {500, {1, 0.5f}}, {800, {0, 1.5f}}}, 800),
              AnimationTrack::MORPH_WEIGHTS, walk);

        wrap->setName("wrap");
        world->addChild(wrap);
        auto w = sequence(KS::LINEAR, 3, {{600, {6, 0, 0}}, {50, {99, 99, 99}}, {0, {0, 0, 0}}, {300, {0, 3, 0}}}, 700);
        w->setValidRange(2, 0);
        track(*wrap, w, AnimationTrack::TRANSLATION, walk);

        spinner = triangle("spinner");
        world->addChild(spinner);
        auto c = sequence(KS::CUBICSPLINE, 3, {{0, {0, 0, 0}}, {400, {2, 1, 0}}, {1000, {0, -1, 5}}}, 1000);
        const float in[][3] = {{0, 0, 0}, {0.01f, -0.002f, 0}, {0.003f, 0, -0.02f}};
        const float out[][3] = {{0.005f, 0.001f, 0}, {-0.004f, 0.002f, 0.01f}, {0, 0, 0}};
        for (int k = 0; k < 3; ++k) c->setTangents(k, in[k], out[k]);
        track(*spinner, c, AnimationTrack::TRANSLATION, bounce);
    }
};

} // namespace loaders_test
