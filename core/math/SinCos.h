#pragma once
/// @file SinCos.h
/// The sine and cosine of an angle together, for the control step's hot paths: the plant,
/// the reference and the disturbance take four pairs per step. Written out here so that
/// they inline and share their argument reduction; within 2 units in the last place of
/// the library's (tests/core/dynamics/test_sin_cos.cpp), which they fall back to outside
/// |θ| ≤ 2²⁰ rad and for non-finite θ.

#include <bit>
#include <cmath>
#include <cstdint>

namespace sa {

/// sin θ and cos θ of one angle.
struct SinCos {
    double s = 0.0;
    double c = 1.0;

    /// Largest |θ| of() reduces itself: |k| = |round(2θ/π)| ≤ 667,544 then fits in 20 bits,
    /// and the high and middle parts of π/2 below have 31 and 32 significant bits, so
    /// k times either (at most 52 bits) is exact in a double.
    static constexpr double kReduceLimit = 1048576.0;

    /// sin θ and cos θ. θ = k π/2 + r with |r| ≤ π/4, r computed with π/2 split in three
    /// parts (Cody–Waite) so it keeps full precision; then the Taylor series of sin r to
    /// r¹⁵ and of cos r to r¹⁶, whose remainders at |r| = π/4 are 5e-17 and 2e-18; then
    /// the quadrant k mod 4 swaps and negates them.
    static SinCos of(double theta) {
        if (!(std::abs(theta) <= kReduceLimit)) return library(theta);
        constexpr double kTwoOverPi = 0.63661977236758134308;
        constexpr double kPio2Hi = 0x1.921fb544p+0, kPio2Mid = 0x1.0b4611a6p-34,
                         kPio2Lo = 0x1.3198a2e037073p-69;
        // Adding 1.5·2⁵² rounds to an integer in the low bits of the mantissa.
        constexpr double kShifter = 0x1.8p52;
        const double shifted = theta * kTwoOverPi + kShifter;
        const double k = shifted - kShifter;
        const double r = ((theta - k * kPio2Hi) - k * kPio2Mid) - k * kPio2Lo;
        // Both series in Estrin's scheme (pairs of terms, then powers r⁴, r⁸), so that the
        // multiplications do not wait on one another; the coefficients are ±1/n!.
        const double r2 = r * r, r4 = r2 * r2, r8 = r4 * r4;
        const double sr =
            r +
            r * r2 *
                ((-1.0 / 6 + r2 * (1.0 / 120)) + r4 * (-1.0 / 5040 + r2 * (1.0 / 362880)) +
                 r8 * ((-1.0 / 39916800 + r2 * (1.0 / 6227020800)) + r4 * (-1.0 / 1307674368000)));
        const double cr =
            1.0 + r2 * ((-0.5 + r2 * (1.0 / 24)) + r4 * (-1.0 / 720 + r2 * (1.0 / 40320)) +
                        r8 * ((-1.0 / 3628800 + r2 * (1.0 / 479001600)) +
                              r4 * (-1.0 / 87178291200 + r2 * (1.0 / 20922789888000))));
        // k mod 4 from the low bits of `shifted` (two's complement keeps it right for k < 0).
        switch (std::bit_cast<std::uint64_t>(shifted) & 3U) {
            case 0:
                return {sr, cr};
            case 1:
                return {cr, -sr};
            case 2:
                return {-sr, -cr};
            default:
                return {-cr, sr};
        }
    }

    /// The C library's sin and cos (one sincos call for the pair).
    static SinCos library(double theta) { return {std::sin(theta), std::cos(theta)}; }

    /// Largest |δ| that shifted() handles by its series; larger steps call of(θ + δ).
    static constexpr double kSeriesLimit = 0.0625;
    /// Up to this |δ| (the RK4 stages' offsets below ~8 rad/s at 1 kHz) shorter series do.
    static constexpr double kShortSeriesLimit = 0.0078125;

    /// sin and cos of θ + δ given those of θ: sin δ and cos δ by their Taylor series,
    /// then the angle-addition formulas. The series stop where their remainders fall below
    /// 4e-19: δ⁷/7! and δ⁸/8! for |δ| ≤ 2⁻⁷, δ¹¹/11! and δ¹⁰/10! for |δ| ≤ 1/16. So the
    /// result differs from the library's sin and cos of θ + δ by a few units in the last
    /// place: the rounding of this arithmetic.
    [[nodiscard]] SinCos shifted(double theta, double delta) const {
        const double d2 = delta * delta, d4 = d2 * d2;
        double sd = 0.0, cdm1 = 0.0;  // sin δ and cos δ − 1, in Estrin's scheme as above
        if (std::abs(delta) <= kShortSeriesLimit) {
            // sin δ = δ (1 − δ²/3! + δ⁴/5!),  cos δ − 1 = −δ²/2! + δ⁴/4! − δ⁶/6!
            sd = delta * ((1.0 - d2 * (1.0 / 6)) + d4 * (1.0 / 120));
            cdm1 = d2 * -0.5 + d4 * (1.0 / 24 - d2 * (1.0 / 720));
        } else if (std::abs(delta) <= kSeriesLimit) {
            // two terms more of each: + δ⁸/9! − δ⁶/7! (sin), + δ⁸/8! (cos)
            const double d8 = d4 * d4;
            sd = delta * ((1.0 - d2 * (1.0 / 6)) + d4 * (1.0 / 120 - d2 * (1.0 / 5040)) +
                          d8 * (1.0 / 362880));
            cdm1 = d2 * -0.5 + d4 * (1.0 / 24 - d2 * (1.0 / 720)) + d8 * (1.0 / 40320);
        } else {
            return of(theta + delta);  // a large or non-finite step
        }
        // cos δ − 1 rather than cos δ keeps the small correction separate from the 1.
        return {s + (s * cdm1 + c * sd), c + (c * cdm1 - s * sd)};
    }
};

}  // namespace sa
