// KeyframeSequence: keyframes (an integer time and a vector of floats each) and
// how to interpolate between them (M3G 1.1 / JSR-184 §KeyframeSequence). An
// AnimationTrack samples it at a sequence time given by its AnimationController.
//
// Sampling, as Nokia's M3G core does it (m3g_keyframesequence.c, m3gGetSample):
// * only the valid range [first, last] is used; it may wrap (first > last:
//   keyframes first … n−1, 0 … last, in that order);
// * CONSTANT: before the first valid key → its value, at or after the last → the
//   last value; LOOP: time is taken modulo the duration into
//   [t_first, t_first + duration), and the segment from the last key back to the
//   first (length duration − t_last + t_first) is interpolated like any other;
// * in a segment [k, k+1] with s = (t − t_k) / Δ_k:
//   LINEAR  (1 − s)·v_k + s·v_{k+1} per component;  STEP  v_k;
//   SLERP   M3G's slerp (no shortest-arc flip, see Interpolation.h);
//   SPLINE  Hermite with Catmull-Rom tangents scaled for uneven spacing:
//           T_k = ½(v_{k+1} − v_{k−1}),  out-tangent T_k · 2Δ_k / (Δ_{k−1} + Δ_k),
//           in-tangent T_k · 2Δ_{k−1} / (Δ_{k−1} + Δ_k); for CONSTANT sequences both
//           are 0 at the first and last valid keys (Nokia's m3gIncoming/Outgoing-
//           TangentScale);
//   SQUAD   squad(s, q_k, a_k, b_{k+1}, q_{k+1}) with, writing L(p, q) = log(p*·q)
//           and c_k = ½(L(q_k, q_{k+1}) + L(q_{k−1}, q_k)) (the same scales S):
//           a_k = q_k · exp(½(S_out·c_k − L(q_k, q_{k+1}))),
//           b_k = q_k · exp(½(L(q_{k−1}, q_k) − S_in·c_k))   (m3gPrecalculateAB);
//   CUBICSPLINE (a Tessera extension for glTF 2.0, Appendix C) Hermite with the
//           tangents given per keyframe (setTangents), in value units per unit of
//           sequence time, scaled by the segment length Δ_k:
//           (2s³−3s²+1)·v_k + (s³−2s²+s)·Δ_k·b_k + (−2s³+3s²)·v_{k+1} + (s³−s²)·Δ_k·a_{k+1}
//           with b_k the out-tangent of k and a_{k+1} the in-tangent of k+1 (0 until
//           set). Values are not normalised: a quaternion track is renormalised by
//           the ORIENTATION property (AnimationTarget), as glTF asks.
// Quaternion keyframes (SLERP, SQUAD) are x, y, z, w and are normalised when set.
#pragma once

#include <engine/Object3D.h>

#include <span>
#include <vector>

namespace tessera {

class KeyframeSequence : public Object3D {
public:
    /// M3G's five, then CUBICSPLINE (not an M3G constant: glTF's cubic spline).
    enum Interpolation { LINEAR = 176, SLERP = 177, SPLINE = 178, SQUAD = 179, STEP = 180, CUBICSPLINE = 181 };
    enum RepeatMode { CONSTANT = 192, LOOP = 193 };

    /// Expects numKeyframes ≥ 1, numComponents ≥ 1, a known interpolation and 4
    /// components for SLERP and SQUAD; throws IllegalArgument otherwise. Keyframes
    /// start at time 0 with zero values; the valid range is all keyframes, the
    /// duration 0 (it must be set before the sequence is sampled), CONSTANT.
    KeyframeSequence(int numKeyframes, int numComponents, Interpolation interpolation);

    /// Sets keyframe `index` to (time, value). Expects index in range
    /// (IndexOutOfBounds), time ≥ 0 and at least getComponentCount() values
    /// (IllegalArgument). The order of times is checked when sampling.
    void setKeyframe(int index, int time, std::span<const float> value);
    /// Returns the time of keyframe `index` and copies its value into `value` when
    /// it is not empty. Expects index in range and `value` empty or large enough.
    int getKeyframe(int index, std::span<float> value) const;

    /// CUBICSPLINE only: sets keyframe `index`'s in-tangent (arriving) and out-tangent
    /// (leaving), each getComponentCount() values per unit of sequence time. Expects
    /// index in range (IndexOutOfBounds), a CUBICSPLINE sequence (IllegalState) and
    /// enough values in both (IllegalArgument).
    void setTangents(int index, std::span<const float> inTangent, std::span<const float> outTangent);
    /// CUBICSPLINE only: copies keyframe `index`'s in- and out-tangent (as set; 0 until
    /// then) into `inTangent` and `outTangent`. Expects index in range, a CUBICSPLINE
    /// sequence and room for getComponentCount() values in both, as setTangents.
    void getTangents(int index, std::span<float> inTangent, std::span<float> outTangent) const;

    /// Keyframes first … last (wrapping past the end when first > last) are used.
    /// Expects both in [0, getKeyframeCount()) (IndexOutOfBounds).
    void setValidRange(int first, int last);
    int getValidRangeFirst() const noexcept { return first_; }
    int getValidRangeLast() const noexcept { return last_; }

    /// Expects duration > 0 (IllegalArgument).
    void setDuration(int duration);
    int getDuration() const noexcept { return duration_; }
    /// Expects CONSTANT or LOOP (IllegalArgument).
    void setRepeatMode(RepeatMode mode);
    RepeatMode getRepeatMode() const noexcept { return repeat_; }

    int getKeyframeCount() const noexcept { return numKeyframes_; }
    int getComponentCount() const noexcept { return numComponents_; }
    Interpolation getInterpolationType() const noexcept { return interpolation_; }

    /// Writes the value at `sequenceTime` into `out` (getComponentCount() floats) and
    /// returns how much later, in sequence time, the value may next change
    /// (0x7FFFFFFF: never; 1: it changes continuously). Throws IllegalState when the
    /// valid keyframes' times decrease or the last one exceeds the duration (also
    /// when the duration was never set), as M3G checks at animate time.
    int sample(int sequenceTime, std::span<float> out) const;
    /// Throws IllegalState, naming `call`, when sample() would.
    void checkValid(const char* call) const;

    /// A copy of the keyframes, range, duration and mode (Object3D::duplicate()).
    Ref<Object3D> duplicate() const override;

private:
    int next(int k) const noexcept;
    int prev(int k) const noexcept;
    int delta(int k) const noexcept;
    float inScale(int k) const noexcept;
    float outScale(int k) const noexcept;
    const float* value(int k) const noexcept;
    void updateTangents() const;
    /// setTangents' and getTangents' argument checks.
    void checkTangents(const char* call, int index, std::size_t inSize, std::size_t outSize) const;

    int numKeyframes_, numComponents_;
    Interpolation interpolation_;
    RepeatMode repeat_ = CONSTANT;
    int first_ = 0, last_;
    int duration_ = 0;
    std::vector<int> times_;
    std::vector<float> values_;
    // Derived from the keyframes on the first sample after a change (M3G's "dirty").
    mutable bool dirty_ = true;
    mutable std::vector<float> inTangents_, outTangents_; // SPLINE (derived), CUBICSPLINE (set)
    mutable std::vector<float> a_, b_;                    // SQUAD, 4 floats (x, y, z, w) each
};

} // namespace tessera
