// KeyframeSequence sampling against the M3G 1.1 formulas written out here (and
// values computed by hand): every interpolation mode, CONSTANT ends, the LOOP
// wrap segment, valid ranges (a wrapped one too), uneven SPLINE spacing, and the
// exact error texts.
#include <engine/KeyframeSequence.h>

#include "ErrorOf.h"

#include <catch2/catch.hpp>
#include <glm/trigonometric.hpp>

#include <array>
#include <cmath>
#include <vector>

using namespace tessera;

namespace {
constexpr int NEVER = 0x7FFFFFFF;

Ref<KeyframeSequence> makeSeq(KeyframeSequence::Interpolation mode, std::vector<int> times,
                              std::vector<std::vector<float>> values, int duration) {
    auto s = std::make_shared<KeyframeSequence>(int(times.size()), int(values[0].size()), mode);
    for (std::size_t i = 0; i < times.size(); ++i) s->setKeyframe(int(i), times[i], values[i]);
    s->setDuration(duration);
    return s;
}

std::vector<float> at(const KeyframeSequence& s, int t, int* validity = nullptr) {
    std::vector<float> out(std::size_t(s.getComponentCount()));
    const int v = s.sample(t, out);
    if (validity) *validity = v;
    return out;
}

float at1(const KeyframeSequence& s, int t) { return at(s, t)[0]; }

using tessera::test::errorOf;

// The cubic Hermite basis (M3G: m3gHermite).
float hermite(float s, float p0, float p1, float t0, float t1) {
    return (2 * s * s * s - 3 * s * s + 1) * p0 + (-2 * s * s * s + 3 * s * s) * p1 +
           (s * s * s - 2 * s * s + s) * t0 + (s * s * s - s * s) * t1;
}
} // namespace

TEST_CASE("KeyframeSequence: LINEAR with CONSTANT ends", "[engine][animation]") {
    auto s = makeSeq(KeyframeSequence::LINEAR, {0, 100, 300}, {{0, 10}, {10, 30}, {20, 30}}, 400);
    int v = 0;
    CHECK(at(*s, 50, &v) == std::vector<float>{5, 20});
    CHECK(v == 1);
    CHECK(at(*s, 200) == std::vector<float>{15, 30}); // s = (200 − 100) / 200
    CHECK(at(*s, 100, &v) == std::vector<float>{10, 30});
    CHECK(v == 1);
    // Past the last key: its value, for ever.
    CHECK(at(*s, 300, &v) == std::vector<float>{20, 30});
    CHECK(v == NEVER);
    CHECK(at(*s, 5000) == std::vector<float>{20, 30});
    // Before the first key (t_first = 20 here): its value until t_first.
    auto late = makeSeq(KeyframeSequence::LINEAR, {20, 120}, {{1}, {3}}, 200);
    CHECK(at(*late, 5, &v) == std::vector<float>{1});
    CHECK(v == 15);
    CHECK(at1(*late, -100) == 1.0f);
}

TEST_CASE("KeyframeSequence: LOOP interpolates the wrap segment back to the first key", "[engine][animation]") {
    auto s = makeSeq(KeyframeSequence::LINEAR, {0, 100, 300}, {{0, 10}, {10, 30}, {20, 30}}, 400);
    s->setRepeatMode(KeyframeSequence::LOOP);
    // Last key (300) → first key (0 + 400): length 100; at 350, s = 0.5.
    CHECK(at(*s, 350) == std::vector<float>{10, 20});
    CHECK(at(*s, 450) == std::vector<float>{5, 20});   // 450 mod 400 = 50
    CHECK(at(*s, -50) == std::vector<float>{10, 20});  // −50 → 350
    CHECK(at(*s, 1200) == std::vector<float>{0, 10});  // exactly on key 0

    // First key at 50: times before it belong to the wrap segment of the previous
    // period: 10 → 210, segment 150 → 250 (length 200 − 150 + 50 = 100), s = 0.6.
    auto t = makeSeq(KeyframeSequence::LINEAR, {50, 150}, {{0}, {10}}, 200);
    t->setRepeatMode(KeyframeSequence::LOOP);
    CHECK(at1(*t, 10) == Approx(10.0f + 0.6f * (0.0f - 10.0f)));
    CHECK(at1(*t, 100) == Approx(5.0f));
}

TEST_CASE("KeyframeSequence: STEP holds the key and says when it changes", "[engine][animation]") {
    auto s = makeSeq(KeyframeSequence::STEP, {0, 100, 250}, {{1}, {2}, {3}}, 300);
    int v = 0;
    CHECK(at(*s, 99, &v)[0] == 1.0f);
    CHECK(v == 1);
    CHECK(at(*s, 120, &v)[0] == 2.0f);
    CHECK(v == 130);
    CHECK(at(*s, 250, &v)[0] == 3.0f);
    CHECK(v == NEVER);
    s->setRepeatMode(KeyframeSequence::LOOP);
    CHECK(at(*s, 260, &v)[0] == 3.0f);
    CHECK(v == 40); // the wrap segment is 300 − 250 + 0 = 50 long, 10 of it gone
    CHECK(at(*s, 310, &v)[0] == 1.0f);
    CHECK(v == 90);
}

TEST_CASE("KeyframeSequence: valid ranges, a wrapped one included", "[engine][animation]") {
    // Keys 0 and 4 are outside [1, 3] and would break the order if they were used.
    auto s = makeSeq(KeyframeSequence::LINEAR, {900, 100, 200, 300, 0}, {{-1}, {10}, {20}, {30}, {-1}}, 1000);
    s->setValidRange(1, 3);
    CHECK(at1(*s, 50) == 10.0f);
    CHECK(at1(*s, 250) == 25.0f);
    CHECK(at1(*s, 400) == 30.0f);

    // first = 3 > last = 1: the keys in order 3, 4, 0, 1; key 2 is unused.
    auto w = makeSeq(KeyframeSequence::LINEAR, {200, 300, 9999, 0, 100}, {{20}, {30}, {-1}, {0}, {10}}, 400);
    w->setValidRange(3, 1);
    CHECK(w->getValidRangeFirst() == 3);
    CHECK(w->getValidRangeLast() == 1);
    CHECK(at1(*w, 50) == 5.0f);   // key 3 → key 4
    CHECK(at1(*w, 150) == 15.0f); // key 4 → key 0 across the end of the array
    CHECK(at1(*w, 250) == 25.0f); // key 0 → key 1
    CHECK(at1(*w, 350) == 30.0f); // CONSTANT after key 1
    w->setRepeatMode(KeyframeSequence::LOOP);
    CHECK(at1(*w, 350) == 15.0f); // key 1 (30) → key 3 (0 + 400), s = 0.5
}

TEST_CASE("KeyframeSequence: SPLINE tangents for uneven spacing (M3G)", "[engine][animation]") {
    // Keys (t, v): (0, 0) (100, 10) (400, 30) (600, 20). Segment lengths Δ0 = 100,
    // Δ1 = 300, Δ2 = 200. At key k: T = ½(v_{k+1} − v_{k−1}),
    // out = T·2Δ_k/(Δ_{k−1}+Δ_k), in = T·2Δ_{k−1}/(Δ_{k−1}+Δ_k); CONSTANT: 0 at both ends.
    auto s = makeSeq(KeyframeSequence::SPLINE, {0, 100, 400, 600}, {{0}, {10}, {30}, {20}}, 600);
    const float T1 = 0.5f * (30 - 0), out1 = T1 * 2 * 300 / 400.0f, in1 = T1 * 2 * 100 / 400.0f; // 22.5, 7.5
    const float T2 = 0.5f * (20 - 10), in2 = T2 * 2 * 300 / 500.0f;                              // 6
    // Segment 1 → 2 at t = 250: s = 0.5 → 5 + 15 + 22.5/8 − 6/8 = 22.0625.
    CHECK(at1(*s, 250) == Approx(22.0625f));
    CHECK(at1(*s, 250) == Approx(hermite(0.5f, 10, 30, out1, in2)));
    CHECK(at1(*s, 175) == Approx(hermite(0.25f, 10, 30, out1, in2)));
    // Segment 0 → 1: key 0 is an end, so its tangent is 0: 5 − 7.5/8 at s = 0.5.
    CHECK(at1(*s, 50) == Approx(4.0625f));
    CHECK(at1(*s, 80) == Approx(hermite(0.8f, 0, 10, 0, in1)));
    // The keys themselves.
    CHECK(at1(*s, 400) == 30.0f);

    // LOOP with duration 800: the wrap segment 600 → 800 is Δ3 = 200, and key 0 gets
    // a tangent from its neighbours across the loop: T0 = ½(10 − 20) = −5,
    // out0 = T0·2Δ0/(Δ3+Δ0).
    s->setDuration(800);
    s->setRepeatMode(KeyframeSequence::LOOP);
    const float out0 = -5.0f * 2 * 100 / 300.0f;
    CHECK(at1(*s, 50) == Approx(hermite(0.5f, 0, 10, out0, in1)));
    // Wrap segment 3 → 0 at t = 700 (s = 0.5): key 3's T = ½(v0 − v2) = −15,
    // out3 = T·2Δ3/(Δ2+Δ3) = −15; key 0's in = T0·2Δ3/(Δ3+Δ0).
    const float out3 = -15.0f * 2 * 200 / 400.0f, in0 = -5.0f * 2 * 200 / 300.0f;
    CHECK(at1(*s, 700) == Approx(hermite(0.5f, 20, 0, out3, in0)));
}

TEST_CASE("KeyframeSequence: SLERP follows M3G (no shortest-arc flip)", "[engine][animation]") {
    const float c45 = std::cos(glm::radians(45.0f)), s45 = std::sin(glm::radians(45.0f));
    // Identity → 90° about z: at s = 0.5, 45° about z.
    auto s = makeSeq(KeyframeSequence::SLERP, {0, 100}, {{0, 0, 0, 1}, {0, 0, s45, c45}}, 100);
    auto q = at(*s, 50);
    CHECK(q[0] == Approx(0.0f).margin(1e-6));
    CHECK(q[2] == Approx(std::sin(glm::radians(22.5f))));
    CHECK(q[3] == Approx(std::cos(glm::radians(22.5f))));
    // The same rotation written as −q1: M3G does not flip it, so it goes the long way,
    // q = sin((1−s)θ)/sin θ · q0 + sin(sθ)/sin θ · q1 with cos θ = q0·q1 = −cos 45°.
    auto l = makeSeq(KeyframeSequence::SLERP, {0, 100}, {{0, 0, 0, 1}, {0, 0, -s45, -c45}}, 100);
    const float theta = std::acos(-c45), k0 = std::sin(0.75f * theta) / std::sin(theta),
                k1 = std::sin(0.25f * theta) / std::sin(theta);
    q = at(*l, 25);
    CHECK(q[2] == Approx(k1 * -s45));
    CHECK(q[3] == Approx(k0 + k1 * -c45));
    // Keyframes are normalised when set.
    auto n = makeSeq(KeyframeSequence::SLERP, {0}, {{0, 0, 0, 2}}, 10);
    CHECK(at(*n, 0) == std::vector<float>{0, 0, 0, 1});
}

TEST_CASE("KeyframeSequence: SQUAD eases between two keys (M3G end intermediates)", "[engine][animation]") {
    // q0 = identity, q1 = θ = 90° about z; CONSTANT, so the end tangent scales are 0:
    // L = log(q0*·q1) = (0, 0, θ/2), a0 = q0·exp(−L/2), b1 = q1·exp(L/2): z rotations
    // with half-angles −θ/4 and 3θ/4. All four are about z, so every slerp is linear in
    // the half-angle: squad = slerp(2s(1−s), slerp(s, q0, q1), slerp(s, a0, b1)) has
    // half-angle sθ/2 + 2s(1−s)·((−θ/4 + sθ) − sθ/2).
    const float theta = glm::radians(90.0f);
    auto s = makeSeq(KeyframeSequence::SQUAD, {0, 100},
                     {{0, 0, 0, 1}, {0, 0, std::sin(theta / 2), std::cos(theta / 2)}}, 100);
    for (float u : {0.1f, 0.25f, 0.5f, 0.8f}) {
        const float half = u * theta / 2 + 2 * u * (1 - u) * ((-theta / 4 + u * theta) - u * theta / 2);
        const auto q = at(*s, int(std::lround(u * 100)));
        CHECK(q[0] == Approx(0.0f).margin(1e-6));
        CHECK(q[1] == Approx(0.0f).margin(1e-6));
        CHECK(q[2] == Approx(std::sin(half)));
        CHECK(q[3] == Approx(std::cos(half)));
    }
}

TEST_CASE("KeyframeSequence: getters and getKeyframe", "[engine][animation]") {
    KeyframeSequence s(3, 2, KeyframeSequence::SPLINE);
    CHECK(s.getKeyframeCount() == 3);
    CHECK(s.getComponentCount() == 2);
    CHECK(s.getInterpolationType() == KeyframeSequence::SPLINE);
    CHECK(s.getRepeatMode() == KeyframeSequence::CONSTANT);
    CHECK(s.getDuration() == 0);
    CHECK(s.getValidRangeFirst() == 0);
    CHECK(s.getValidRangeLast() == 2);
    const std::array<float, 2> v{3, 4};
    s.setKeyframe(1, 70, v);
    std::array<float, 2> got{};
    CHECK(s.getKeyframe(1, got) == 70);
    CHECK(got == v);
    CHECK(s.getKeyframe(0, {}) == 0);
}

TEST_CASE("KeyframeSequence: error messages", "[engine][animation][errors]") {
    using K = KeyframeSequence;
    CHECK(errorOf([] { K(0, 1, K::LINEAR); }) ==
          std::pair{ErrorCode::IllegalArgument, std::string("KeyframeSequence::KeyframeSequence(): keyframe count 0 must be >= 1")});
    CHECK(errorOf([] { K(2, 3, K::SLERP); }) ==
          std::pair{ErrorCode::IllegalArgument, std::string("KeyframeSequence::KeyframeSequence(): SLERP needs 4 components, not 3")});
    CHECK(errorOf([] { K(2, 1, K::SQUAD); }) ==
          std::pair{ErrorCode::IllegalArgument, std::string("KeyframeSequence::KeyframeSequence(): SQUAD needs 4 components, not 1")});
    CHECK(errorOf([] { K(2, 1, K::Interpolation(182)); }) ==
          std::pair{ErrorCode::IllegalArgument, std::string("KeyframeSequence::KeyframeSequence(): unknown interpolation 182")});
    K s(2, 2, K::LINEAR);
    const std::array<float, 2> v{1, 2};
    CHECK(errorOf([&] { s.setKeyframe(2, 0, v); }) ==
          std::pair{ErrorCode::IndexOutOfBounds, std::string("KeyframeSequence::setKeyframe(): index 2 out of range [0, 2)")});
    CHECK(errorOf([&] { s.setKeyframe(0, -5, v); }) ==
          std::pair{ErrorCode::IllegalArgument, std::string("KeyframeSequence::setKeyframe(): time -5 is negative")});
    CHECK(errorOf([&] { s.setKeyframe(0, 0, std::span<const float>(v).first(1)); }) ==
          std::pair{ErrorCode::IllegalArgument, std::string("KeyframeSequence::setKeyframe(): 1 values for 2 components")});
    CHECK(errorOf([&] { s.setValidRange(0, 2); }) ==
          std::pair{ErrorCode::IndexOutOfBounds, std::string("KeyframeSequence::setValidRange(): last 2 out of range [0, 2)")});
    CHECK(errorOf([&] { s.setDuration(0); }) ==
          std::pair{ErrorCode::IllegalArgument, std::string("KeyframeSequence::setDuration(): duration 0 must be > 0")});
    CHECK(errorOf([&] { s.setRepeatMode(K::RepeatMode(7)); }) ==
          std::pair{ErrorCode::IllegalArgument, std::string("KeyframeSequence::setRepeatMode(): unknown repeat mode 7")});

    // Sampling checks the sequence (M3G's IllegalStateException at animate time).
    std::array<float, 2> out{};
    CHECK(errorOf([&] { s.sample(0, out); }) ==
          std::pair{ErrorCode::IllegalState, std::string("KeyframeSequence::sample(): the keyframe sequence's duration is not set")});
    s.setKeyframe(0, 50, v);
    s.setKeyframe(1, 20, v);
    s.setDuration(100);
    CHECK(errorOf([&] { s.sample(0, out); }) ==
          std::pair{ErrorCode::IllegalState, std::string("KeyframeSequence::sample(): keyframe 1 time 20 is before keyframe 0 time 50")});
    s.setKeyframe(1, 120, v);
    CHECK(errorOf([&] { s.sample(0, out); }) ==
          std::pair{ErrorCode::IllegalState, std::string("KeyframeSequence::sample(): last valid keyframe 1 time 120 exceeds the duration 100")});
    s.setValidRange(1, 0); // 120 then 50: decreasing across the wrap
    CHECK(errorOf([&] { s.sample(0, out); }) ==
          std::pair{ErrorCode::IllegalState, std::string("KeyframeSequence::sample(): keyframe 0 time 50 is before keyframe 1 time 120")});
}
