// KeyframeSequence: keyframe storage, M3G's argument checks, and sampling — the
// segment search and the tangents (formulas in KeyframeSequence.h); the
// per-segment maths is animation/Interpolation.cpp.
#include <engine/KeyframeSequence.h>

#include "animation/Interpolation.h"
#include "detail/Check.h"
#include "scene/Duplicate.h"

#include <algorithm>
#include <cmath>

namespace tessera {
namespace {
constexpr int NEVER = 0x7FFFFFFF;

glm::quat toQuat(const float* v) { return glm::quat(v[3], v[0], v[1], v[2]); }
void fromQuat(const glm::quat& q, float* v) { v[0] = q.x; v[1] = q.y; v[2] = q.z; v[3] = q.w; }
} // namespace

KeyframeSequence::KeyframeSequence(int numKeyframes, int numComponents, Interpolation interpolation)
    : numKeyframes_(numKeyframes), numComponents_(numComponents), interpolation_(interpolation),
      last_(numKeyframes - 1) {
    const char* call = "KeyframeSequence::KeyframeSequence()";
    detail::checkArgument(numKeyframes >= 1, call, detail::concat("keyframe count ", numKeyframes, " must be >= 1"));
    detail::checkArgument(numComponents >= 1, call, detail::concat("component count ", numComponents, " must be >= 1"));
    detail::checkArgument(interpolation >= LINEAR && interpolation <= CUBICSPLINE, call,
                          detail::concat("unknown interpolation ", int(interpolation)));
    detail::checkArgument(!((interpolation == SLERP || interpolation == SQUAD) && numComponents != 4), call,
                          detail::concat(interpolation == SLERP ? "SLERP" : "SQUAD", " needs 4 components, not ",
                                         numComponents));
    times_.assign(std::size_t(numKeyframes), 0);
    values_.assign(std::size_t(numKeyframes) * std::size_t(numComponents), 0.0f);
    if (interpolation == CUBICSPLINE) {
        inTangents_.assign(values_.size(), 0.0f);
        outTangents_.assign(values_.size(), 0.0f);
    }
}

void KeyframeSequence::checkTangents(const char* call, int index, std::size_t inSize, std::size_t outSize) const {
    detail::checkIndex(index, numKeyframes_, call);
    if (interpolation_ != CUBICSPLINE)
        raiseError(ErrorCode::IllegalState, detail::concat(call, ": the sequence is not CUBICSPLINE"));
    const std::size_t n = std::size_t(numComponents_);
    detail::checkArgument(inSize >= n && outSize >= n, call,
                          detail::concat(inSize, " and ", outSize, " tangent values for ", n, " components"));
}

void KeyframeSequence::setTangents(int index, std::span<const float> inTangent, std::span<const float> outTangent) {
    checkTangents("KeyframeSequence::setTangents()", index, inTangent.size(), outTangent.size());
    const std::size_t n = std::size_t(numComponents_);
    std::copy_n(inTangent.begin(), n, inTangents_.begin() + std::ptrdiff_t(std::size_t(index) * n));
    std::copy_n(outTangent.begin(), n, outTangents_.begin() + std::ptrdiff_t(std::size_t(index) * n));
    touch();
}

void KeyframeSequence::getTangents(int index, std::span<float> inTangent, std::span<float> outTangent) const {
    checkTangents("KeyframeSequence::getTangents()", index, inTangent.size(), outTangent.size());
    const std::size_t n = std::size_t(numComponents_);
    std::copy_n(inTangents_.begin() + std::ptrdiff_t(std::size_t(index) * n), n, inTangent.begin());
    std::copy_n(outTangents_.begin() + std::ptrdiff_t(std::size_t(index) * n), n, outTangent.begin());
}

void KeyframeSequence::setKeyframe(int index, int time, std::span<const float> value) {
    const char* call = "KeyframeSequence::setKeyframe()";
    detail::checkIndex(index, numKeyframes_, call);
    detail::checkArgument(time >= 0, call, detail::concat("time ", time, " is negative"));
    detail::checkArgument(value.size() >= std::size_t(numComponents_), call,
                          detail::concat(value.size(), " values for ", numComponents_, " components"));
    times_[std::size_t(index)] = time;
    float* v = values_.data() + std::size_t(index) * std::size_t(numComponents_);
    std::copy_n(value.begin(), numComponents_, v);
    if (interpolation_ == SLERP || interpolation_ == SQUAD) {
        // M3G normalises quaternion keyframes; a zero one becomes the identity.
        const glm::quat q = toQuat(v);
        const float len = glm::length(q);
        fromQuat(len > 0.0f && std::isfinite(len) ? q / len : glm::quat(1.0f, 0.0f, 0.0f, 0.0f), v);
    }
    dirty_ = true;
    touch();
}

int KeyframeSequence::getKeyframe(int index, std::span<float> value) const {
    const char* call = "KeyframeSequence::getKeyframe()";
    detail::checkIndex(index, numKeyframes_, call);
    if (!value.empty()) {
        detail::checkArgument(value.size() >= std::size_t(numComponents_), call,
                              detail::concat(value.size(), " values for ", numComponents_, " components"));
        std::copy_n(this->value(index), numComponents_, value.begin());
    }
    return times_[std::size_t(index)];
}

void KeyframeSequence::setValidRange(int first, int last) {
    const char* call = "KeyframeSequence::setValidRange()";
    detail::checkIndex(first, numKeyframes_, call, "first");
    detail::checkIndex(last, numKeyframes_, call, "last");
    first_ = first;
    last_ = last;
    dirty_ = true;
    touch();
}

void KeyframeSequence::setDuration(int duration) {
    detail::checkArgument(duration > 0, "KeyframeSequence::setDuration()",
                          detail::concat("duration ", duration, " must be > 0"));
    duration_ = duration;
    dirty_ = true;
    touch();
}

void KeyframeSequence::setRepeatMode(RepeatMode mode) {
    detail::checkArgument(mode == CONSTANT || mode == LOOP, "KeyframeSequence::setRepeatMode()",
                          detail::concat("unknown repeat mode ", int(mode)));
    repeat_ = mode;
    dirty_ = true; // the end tangents depend on it (Nokia's core misses this)
    touch();
}

// ---- the valid range as a cycle ---------------------------------------------------

int KeyframeSequence::next(int k) const noexcept {
    if (k == last_) return first_;
    return k == numKeyframes_ - 1 ? 0 : k + 1;
}

int KeyframeSequence::prev(int k) const noexcept {
    if (k == first_) return last_;
    return k == 0 ? numKeyframes_ - 1 : k - 1;
}

/// Length of the segment starting at k; from the last key it is the loop-back segment.
int KeyframeSequence::delta(int k) const noexcept {
    if (k == last_) return duration_ - times_[std::size_t(last_)] + times_[std::size_t(first_)];
    return times_[std::size_t(next(k))] - times_[std::size_t(k)];
}

float KeyframeSequence::inScale(int k) const noexcept {
    if (repeat_ == CONSTANT && (k == first_ || k == last_)) return 0.0f;
    const float dPrev = float(delta(prev(k))), d = float(delta(k));
    return dPrev + d > 0.0f ? 2.0f * dPrev / (dPrev + d) : 0.0f;
}

float KeyframeSequence::outScale(int k) const noexcept {
    if (repeat_ == CONSTANT && (k == first_ || k == last_)) return 0.0f;
    const float dPrev = float(delta(prev(k))), d = float(delta(k));
    return dPrev + d > 0.0f ? 2.0f * d / (dPrev + d) : 0.0f;
}

const float* KeyframeSequence::value(int k) const noexcept {
    return values_.data() + std::size_t(k) * std::size_t(numComponents_);
}

void KeyframeSequence::checkValid(const char* call) const {
    if (duration_ <= 0)
        raiseError(ErrorCode::IllegalState, detail::concat(call, ": the keyframe sequence's duration is not set"));
    for (int k = first_; k != last_; k = next(k)) {
        const int n = next(k);
        if (times_[std::size_t(n)] < times_[std::size_t(k)])
            raiseError(ErrorCode::IllegalState,
                       detail::concat(call, ": keyframe ", n, " time ", times_[std::size_t(n)], " is before keyframe ",
                                      k, " time ", times_[std::size_t(k)]));
    }
    if (times_[std::size_t(last_)] > duration_)
        raiseError(ErrorCode::IllegalState, detail::concat(call, ": last valid keyframe ", last_, " time ",
                                                           times_[std::size_t(last_)], " exceeds the duration ",
                                                           duration_));
}

void KeyframeSequence::updateTangents() const {
    const std::size_t n = std::size_t(numComponents_);
    if (interpolation_ == SPLINE) {
        inTangents_.assign(values_.size(), 0.0f);
        outTangents_.assign(values_.size(), 0.0f);
        int k = first_;
        do {
            const float *p = value(prev(k)), *q = value(next(k));
            const float sIn = inScale(k), sOut = outScale(k);
            for (std::size_t i = 0; i < n; ++i) {
                const float t = 0.5f * (q[i] - p[i]);
                inTangents_[std::size_t(k) * n + i] = t * sIn;
                outTangents_[std::size_t(k) * n + i] = t * sOut;
            }
            k = next(k);
        } while (k != first_);
    } else if (interpolation_ == SQUAD) {
        a_.assign(values_.size(), 0.0f);
        b_.assign(values_.size(), 0.0f);
        int k = first_;
        do {
            const glm::quat qPrev = toQuat(value(prev(k))), q = toQuat(value(k)), qNext = toQuat(value(next(k)));
            const glm::vec3 lOut = anim::logDiff(q, qNext), lIn = anim::logDiff(qPrev, q);
            const glm::vec3 c = 0.5f * (lOut + lIn); // the Catmull-Rom tangent in log space
            fromQuat(q * anim::quatExp(0.5f * (outScale(k) * c - lOut)), &a_[std::size_t(k) * 4]);
            fromQuat(q * anim::quatExp(0.5f * (lIn - inScale(k) * c)), &b_[std::size_t(k) * 4]);
            k = next(k);
        } while (k != first_);
    }
    dirty_ = false;
}

int KeyframeSequence::sample(int time, std::span<float> out) const {
    if (dirty_) {
        checkValid("KeyframeSequence::sample()");
        updateTangents();
    }
    const std::size_t n = std::size_t(numComponents_);
    auto copyKey = [&](int k) { std::copy_n(value(k), n, out.begin()); };
    const int tFirst = times_[std::size_t(first_)], tLast = times_[std::size_t(last_)];

    // Map the time into the valid range (LOOP) or handle the open ends (CONSTANT).
    if (repeat_ == LOOP) {
        time %= duration_;
        if (time < 0) time += duration_;
        if (time < tFirst) time += duration_; // in [tFirst, tFirst + duration) now
    } else if (time < tFirst) {
        copyKey(first_);
        return tFirst - time;
    } else if (time >= tLast) {
        copyKey(last_);
        return NEVER;
    }

    // The segment [start, next(start)) that holds the time.
    int start = first_;
    while (start != last_ && times_[std::size_t(next(start))] <= time) start = next(start);
    const int tStart = times_[std::size_t(start)];

    if (interpolation_ == STEP) {
        copyKey(start);
        return delta(start) - (time - tStart);
    }
    const int d = delta(start);
    if (time == tStart || d <= 0) { // also keeps coincident keys from dividing by zero
        copyKey(start);
        return 1;
    }
    const float s = float(time - tStart) / float(d);
    const int end = next(start);
    switch (interpolation_) {
    case LINEAR:
        anim::lerp(out.first(n), s, {value(start), n}, {value(end), n});
        break;
    case CUBICSPLINE: {
        // glTF's tangents are per unit of time: scaled by the segment length to be
        // per unit of s, as hermite() wants them.
        std::vector<float> t0(n), t1(n);
        for (std::size_t i = 0; i < n; ++i) {
            t0[i] = outTangents_[std::size_t(start) * n + i] * float(d);
            t1[i] = inTangents_[std::size_t(end) * n + i] * float(d);
        }
        anim::hermite(out.first(n), s, {value(start), n}, {value(end), n}, t0, t1);
        break;
    }
    case SPLINE:
        anim::hermite(out.first(n), s, {value(start), n}, {value(end), n},
                      {&outTangents_[std::size_t(start) * n], n}, {&inTangents_[std::size_t(end) * n], n});
        break;
    case SLERP:
        fromQuat(anim::slerp(s, toQuat(value(start)), toQuat(value(end))), out.data());
        break;
    case SQUAD:
        fromQuat(anim::squad(s, toQuat(value(start)), toQuat(&a_[std::size_t(start) * 4]),
                             toQuat(&b_[std::size_t(end) * 4]), toQuat(value(end))),
                 out.data());
        break;
    case STEP: break; // handled above
    }
    return 1;
}

Ref<Object3D> KeyframeSequence::duplicate() const { return detail::makeDuplicate(*this); }

} // namespace tessera
