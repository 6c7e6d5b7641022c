// KeyframeSequence CUBICSPLINE (Tessera's glTF 2.0 extension): the glTF Appendix C
// Hermite written out here, with tangents given per unit of sequence time and
// scaled by the segment length; CONSTANT ends, LOOP's wrap segment, the checks.
#include <engine/KeyframeSequence.h>

#include "ErrorOf.h"

#include <catch2/catch.hpp>

#include <vector>

using namespace tessera;
using tessera::test::errorOf;

namespace {

/// glTF 2.0 Appendix C: p(s) = (2s³−3s²+1)v0 + (s³−2s²+s)Δ·b0 + (−2s³+3s²)v1 + (s³−s²)Δ·a1.
double gltfCubic(double s, double delta, double v0, double b0, double v1, double a1) {
    const double s2 = s * s, s3 = s2 * s;
    return (2 * s3 - 3 * s2 + 1) * v0 + (s3 - 2 * s2 + s) * delta * b0 + (-2 * s3 + 3 * s2) * v1 +
           (s3 - s2) * delta * a1;
}

float sample1(const KeyframeSequence& k, int t) {
    float v = 0.0f;
    k.sample(t, std::span<float>(&v, 1));
    return v;
}

} // namespace

TEST_CASE("KeyframeSequence: CUBICSPLINE follows glTF's Hermite with time-scaled tangents", "[engine][animation]") {
    // Keys at 100 (value 1) and 500 (value 3); out-tangent of key 0 = 0.02 per unit,
    // in-tangent of key 1 = −0.01 per unit (the other two must not matter).
    KeyframeSequence k(2, 1, KeyframeSequence::CUBICSPLINE);
    const float v0[] = {1.0f}, v1[] = {3.0f};
    k.setKeyframe(0, 100, v0);
    k.setKeyframe(1, 500, v1);
    const float in0[] = {7.0f}, out0[] = {0.02f}, in1[] = {-0.01f}, out1[] = {9.0f};
    k.setTangents(0, in0, out0);
    k.setTangents(1, in1, out1);
    k.setDuration(600);
    for (int t : {100, 150, 200, 300, 421, 499}) {
        const double s = (t - 100) / 400.0;
        INFO("t = " << t);
        CHECK(sample1(k, t) == Approx(gltfCubic(s, 400.0, 1.0, 0.02, 3.0, -0.01)).epsilon(1e-5));
    }
    // Halfway: (v0 + v1)/2 + Δ/8·(b0 − a1) = 2 + 50·0.03 = 3.5.
    CHECK(sample1(k, 300) == Approx(3.5f).epsilon(1e-6));
    // CONSTANT ends: the key values themselves.
    CHECK(sample1(k, 0) == 1.0f);
    CHECK(sample1(k, 550) == 3.0f);
}

TEST_CASE("KeyframeSequence: CUBICSPLINE without tangents is a smoothstep; LOOP wraps", "[engine][animation]") {
    KeyframeSequence k(2, 2, KeyframeSequence::CUBICSPLINE);
    const float v0[] = {0.0f, 10.0f}, v1[] = {4.0f, 2.0f};
    k.setKeyframe(0, 0, v0);
    k.setKeyframe(1, 100, v1);
    k.setDuration(200);
    k.setRepeatMode(KeyframeSequence::LOOP);
    std::vector<float> out(2);
    k.sample(25, out);
    const double s = 0.25, h = 3 * s * s - 2 * s * s * s; // tangents 0: (−2s³+3s²)
    CHECK(out[0] == Approx(4.0 * h));
    CHECK(out[1] == Approx(10.0 + (2.0 - 10.0) * h));
    // The wrap segment [100, 200) goes from key 1 back to key 0: at 150, halfway.
    k.sample(350, out);
    CHECK(out[0] == Approx(2.0f));
    CHECK(out[1] == Approx(6.0f));
}

TEST_CASE("KeyframeSequence: setTangents checks its arguments", "[engine][animation]") {
    KeyframeSequence spline(2, 3, KeyframeSequence::CUBICSPLINE);
    KeyframeSequence linear(2, 3, KeyframeSequence::LINEAR);
    const float three[] = {0, 0, 0}, two[] = {0, 0};
    CHECK(errorOf([&] { linear.setTangents(0, three, three); }) ==
          std::pair{ErrorCode::IllegalState, std::string("KeyframeSequence::setTangents(): the sequence is not CUBICSPLINE")});
    CHECK(errorOf([&] { spline.setTangents(0, two, three); }) ==
          std::pair{ErrorCode::IllegalArgument,
                    std::string("KeyframeSequence::setTangents(): 2 and 3 tangent values for 3 components")});
    CHECK(errorOf([&] { spline.setTangents(2, three, three); }).first == ErrorCode::IndexOutOfBounds);
}

TEST_CASE("KeyframeSequence: getTangents gives back what setTangents set, 0 before", "[engine][animation]") {
    KeyframeSequence spline(2, 3, KeyframeSequence::CUBICSPLINE);
    float in[3] = {9, 9, 9}, out[3] = {9, 9, 9};
    spline.getTangents(1, in, out);
    CHECK(std::vector<float>(in, in + 3) == std::vector<float>{0, 0, 0});
    CHECK(std::vector<float>(out, out + 3) == std::vector<float>{0, 0, 0});
    const float a[] = {1.5f, -2, 0.25f}, b[] = {-7, 3e-5f, 4};
    spline.setTangents(1, a, b);
    spline.getTangents(1, in, out);
    CHECK(std::vector<float>(in, in + 3) == std::vector<float>(a, a + 3));
    CHECK(std::vector<float>(out, out + 3) == std::vector<float>(b, b + 3));
    spline.getTangents(0, in, out); // the other keyframe is untouched
    CHECK(std::vector<float>(in, in + 3) == std::vector<float>{0, 0, 0});

    KeyframeSequence linear(2, 3, KeyframeSequence::LINEAR);
    float two[2];
    CHECK(errorOf([&] { linear.getTangents(0, in, out); }) ==
          std::pair{ErrorCode::IllegalState, std::string("KeyframeSequence::getTangents(): the sequence is not CUBICSPLINE")});
    CHECK(errorOf([&] { spline.getTangents(0, two, out); }).first == ErrorCode::IllegalArgument);
    CHECK(errorOf([&] { spline.getTangents(2, in, out); }).first == ErrorCode::IndexOutOfBounds);
}
