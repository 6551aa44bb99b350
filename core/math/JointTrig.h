#pragma once
/// @file JointTrig.h
/// sin and cos of both joint angles, as the dynamics use them. RK4 evaluates the dynamics
/// at four states that differ from the step's start by a few milliradians; moving the
/// start's sines by the angle-addition formulas (SinCos::shifted) costs a handful of
/// multiplications instead of three more sine evaluations per stage.

#include "math/SinCos.h"
#include "math/Vec.h"

namespace sa {

/// sin and cos of q1 and q2, with the difference angle's the model needs.
struct JointTrig {
    SinCos q1, q2;

    static JointTrig of(const Vec2& q) { return {SinCos::of(q(0)), SinCos::of(q(1))}; }

    /// sin(q1 − q2) = s1 c2 − c1 s2.
    [[nodiscard]] double sinDiff() const { return q1.s * q2.c - q1.c * q2.s; }
    /// cos(q1 − q2) = c1 c2 + s1 s2, the paper's form of M12 (section V).
    [[nodiscard]] double cosDiff() const { return q1.c * q2.c + q1.s * q2.s; }

    /// The trig of q + δ from that of q (see SinCos::shifted).
    [[nodiscard]] JointTrig shifted(const Vec2& q, const Vec2& delta) const {
        return {q1.shifted(q(0), delta(0)), q2.shifted(q(1), delta(1))};
    }
};

}  // namespace sa
