#pragma once
/// @file JointTrig.h
/// sin and cos of both joint angles, and how to carry them to a nearby angle without
/// calling the library's sine again. RK4 evaluates the dynamics at four states that
/// differ from the step's start by a few milliradians; moving the start's sines by the
/// angle-addition formulas costs a handful of multiplications instead of six calls.

#include <cmath>

#include "dynamics/Types.h"

namespace sa {

/// sin θ and cos θ of one angle.
struct SinCos {
    double s = 0.0;
    double c = 1.0;

    /// From the library's sin and cos (one sincos call for the pair).
    static SinCos of(double theta) { return {std::sin(theta), std::cos(theta)}; }

    /// Largest |δ| that shifted() handles by its series; larger steps call the library.
    static constexpr double kSeriesLimit = 0.0625;

    /// sin and cos of θ + δ given those of θ: sin δ and cos δ by their Taylor series,
    /// then the angle-addition formulas. For |δ| ≤ 1/16 the series' remainders are below
    /// 3e-19 (δ¹¹/11! and δ¹⁰/10!), so the result differs from the library's sin and cos
    /// of θ + δ by a few units in the last place: the rounding of this arithmetic.
    [[nodiscard]] SinCos shifted(double theta, double delta) const {
        if (!(std::abs(delta) <= kSeriesLimit)) return of(theta + delta);
        // sin δ = δ (1 − δ²/3! + δ⁴/5! − δ⁶/7! + δ⁸/9!) and
        // cos δ − 1 = −δ²/2! + δ⁴/4! − δ⁶/6! + δ⁸/8!, summed in pairs of terms (Estrin's
        // scheme) so the multiplications do not wait on one another.
        const double d2 = delta * delta, d4 = d2 * d2, d8 = d4 * d4;
        const double sd = delta * ((1.0 - d2 * (1.0 / 6)) + d4 * (1.0 / 120 - d2 * (1.0 / 5040)) +
                                   d8 * (1.0 / 362880));
        const double cdm1 = d2 * -0.5 + d4 * (1.0 / 24 - d2 * (1.0 / 720)) + d8 * (1.0 / 40320);
        // cos δ − 1 rather than cos δ keeps the small correction separate from the 1.
        return {s + (s * cdm1 + c * sd), c + (c * cdm1 - s * sd)};
    }
};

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
