#include "sim/Actuator.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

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

Vec2 Actuator::applyReal(const Vec2& u, double h) {
    const double m = decayOver(h);
    const double T = p_.timeConstant, r = p_.rateLimit;
    Vec2 mean;
    for (int j = 0; j < 2; ++j) {
        const double d = u(j) - a_(j);
        if (T > 0.0 && (r == 0.0 || std::abs(d) <= r * T)) {
            // Not at the rate limit all period: the decay alone, with its factors of h kept.
            mean(j) = u(j) - d * cachedMeanFactor_;
            a_(j) = u(j) - d * (1.0 - m);
            continue;
        }
        const ActuatorPeriod k = actuatorPeriod(p_, a_(j), u(j), h, m);
        a_(j) = k.end;
        mean(j) = k.mean;
    }
    return mean;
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
