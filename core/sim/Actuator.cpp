#include "sim/Actuator.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace sa {

std::span<const Field<ActuatorParams>> ActuatorParams::fields() {
    static const std::array<Field<ActuatorParams>, 2> table{{
        field<&ActuatorParams::timeConstant>(
            {.name = "timeConstant",
             .symbol = "T_a",
             .label = "actuator lag",
             .unit = "s",
             .range = {.min = 0.0, .max = 10.0},
             .doc = "time constant of the first-order lag T ȧ = u − a between the commanded "
                    "and the applied torque; 0 = none"}),
        field<&ActuatorParams::rateLimit>(
            {.name = "rateLimit",
             .label = "torque rate limit",
             .unit = "N·m/s",
             .range = {.min = 0.0, .max = 1.0e9},
             .doc = "bound on the rate of change of the applied torque; 0 = none"}),
    }};
    return table;
}

namespace {

// ∫₀ˢ of the exponential phase a = u − d e^(−t/T), and its value at s; m = 1 − e^(−s/T).
void decay(double u, double d, double T, double s, double m, double& integral, double& end) {
    integral = u * s - d * T * m;
    end = u - d * (1.0 - m);
}

}  // namespace

ActuatorPeriod actuatorPeriod(const ActuatorParams& p, double a0, double u, double h,
                              double decayOverH) {
    const double T = p.timeConstant, r = p.rateLimit;
    const double d = u - a0;
    if (d == 0.0) return {u, u};
    const double sign = d > 0.0 ? 1.0 : -1.0;
    // Time spent at the rate limit: until |u − a| falls to rT (to 0 without lag).
    const double ramp = r > 0.0 ? std::max(0.0, (std::abs(d) - r * T) / r) : 0.0;
    if (ramp >= h) return {a0 + sign * r * h, a0 + sign * r * h * 0.5};
    double integral = a0 * ramp + sign * r * ramp * ramp * 0.5;
    const double a1 = a0 + sign * r * ramp;  // start of the unsaturated phase
    const double rest = h - ramp;
    if (T == 0.0) return {u, (integral + u * rest) / h};
    double tail = 0.0, end = 0.0;
    // 1 − e^(−s/T) by expm1, exact for small s/T; the caller's for a whole period.
    const double m = ramp == 0.0 && decayOverH >= 0.0 ? decayOverH : -std::expm1(-rest / T);
    decay(u, u - a1, T, rest, m, tail, end);
    integral += tail;
    return {end, integral / h};
}

namespace {

// Both joints' period joint by joint: the decay alone while |u − a| ≤ rT, otherwise the exact
// solution of actuatorPeriod. Out of line, so that the common path stays short.
[[gnu::noinline]] Vec2 jointByJoint(const ActuatorParams& p, Vec2& a, const Vec2& u, double h,
                                    double m, double meanFactor) {
    const double T = p.timeConstant, r = p.rateLimit;
    Vec2 mean;
    for (int j = 0; j < 2; ++j) {
        const double d = u(j) - a(j);
        if (T > 0.0 && (r == 0.0 || std::abs(d) <= r * T)) {
            // Not at the rate limit all period: the decay alone, with its factors of h kept.
            mean(j) = u(j) - d * meanFactor;
            a(j) = u(j) - d * (1.0 - m);
            continue;
        }
        const ActuatorPeriod k = actuatorPeriod(p, a(j), u(j), h, m);
        a(j) = k.end;
        mean(j) = k.mean;
    }
    return mean;
}

}  // namespace

Vec2 Actuator::applyReal(const Vec2& u, double h) {
    const double m = decayOver(h);
#if defined(__SSE2__)
    // With a lag, both joints at once, each in one of the two regimes a chattering command
    // switches between at random: the decay alone (|u − a| ≤ rT) or at the rate limit all
    // period (from a, at rate r towards u). Both are computed and one is picked by a mask,
    // since a branch on the regime would be mispredicted at every other step. The same
    // operations as jointByJoint and actuatorPeriod, so the same bits (test_real_arm); a
    // joint that leaves the limit within the period goes there.
    const double T = p_.timeConstant, r = p_.rateLimit;
    if (T > 0.0) {
        const __m128d U = _mm_loadu_pd(u.data()), A = _mm_loadu_pd(a_.data());
        const __m128d D = _mm_sub_pd(U, A);
        const __m128d endFree = _mm_sub_pd(U, _mm_mul_pd(D, _mm_set1_pd(1.0 - m)));
        const __m128d meanFree = _mm_sub_pd(U, _mm_mul_pd(D, _mm_set1_pd(cachedMeanFactor_)));
        __m128d end = endFree, mean = meanFree;
        if (r > 0.0) {
            const __m128d signBit = _mm_set1_pd(-0.0);
            const __m128d absD = _mm_andnot_pd(signBit, D);
            const __m128d bound = _mm_set1_pd(r * T);
            const __m128d free = _mm_cmple_pd(absD, bound);  // false for NaN
            // The time at the limit, (|d| − rT)/r, only decides whether a joint leaves the
            // limit within the period (rare): the pick below does not wait for the division.
            const __m128d ramp = _mm_div_pd(_mm_sub_pd(absD, bound), _mm_set1_pd(r));
            const __m128d limited = _mm_cmpge_pd(ramp, _mm_set1_pd(h));
            if (_mm_movemask_pd(_mm_or_pd(free, limited)) != 3) [[unlikely]]
                return jointByJoint(p_, a_, u, h, m, cachedMeanFactor_);
            // a + sign(d) r h and a + sign(d) r h / 2: the sign bit of d on r h.
            const __m128d sign = _mm_and_pd(signBit, D);
            const double rh = r * h;
            const __m128d endLimited = _mm_add_pd(A, _mm_or_pd(_mm_set1_pd(rh), sign));
            const __m128d meanLimited = _mm_add_pd(A, _mm_or_pd(_mm_set1_pd(rh * 0.5), sign));
            end = _mm_or_pd(_mm_and_pd(free, endFree), _mm_andnot_pd(free, endLimited));
            mean = _mm_or_pd(_mm_and_pd(free, meanFree), _mm_andnot_pd(free, meanLimited));
        }
        _mm_storeu_pd(a_.data(), end);
        Vec2 out;
        _mm_storeu_pd(out.data(), mean);
        return out;
    }
#endif
    return jointByJoint(p_, a_, u, h, m, cachedMeanFactor_);
}

double Actuator::decayOver(double h) {
    if (p_.timeConstant == 0.0) return -1.0;
    if (h != cachedH_ || p_.timeConstant != cachedT_) {
        cachedH_ = h;
        cachedT_ = p_.timeConstant;
        cachedDecay_ = -std::expm1(-h / p_.timeConstant);
        cachedMeanFactor_ = p_.timeConstant * cachedDecay_ / h;  // (T/h)(1 − e^(−h/T))
    }
    return cachedDecay_;
}

void Actuator::loadState(std::span<const double> state) {
    if (state.size() != 2)
        throw std::invalid_argument("actuator: a state of " + std::to_string(state.size()) +
                                    " numbers, expected 2");
    a_ = Vec2(state[0], state[1]);
}

}  // namespace sa
