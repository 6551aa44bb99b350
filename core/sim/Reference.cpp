#include "sim/Reference.h"

#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "math/SinCos.h"
#include "params/Number.h"

namespace sa {

namespace {

// Joint 2 of the sum of sines lags joint 1 by a quarter period, as cos lags sin in the
// paper's sine reference, so the two joints do not move in lockstep.
constexpr double kSinesPhase = std::numbers::pi / 2.0;

// A (sin θ + ½ sin 2θ + ¼ sin 3θ) with θ = ωt + φ, and its time derivatives.
void sumOfSines(double a, double w, double t, double phase, double& q, double& dq, double& ddq) {
    q = dq = ddq = 0.0;
    const std::array<double, 3> weight{1.0, 0.5, 0.25};
    for (int k = 1; k <= 3; ++k) {
        const double th = k * (w * t + phase);
        const double c = a * weight[k - 1];
        const SinCos sc = SinCos::of(th);
        q += c * sc.s;
        dq += c * k * w * sc.c;
        ddq -= c * k * k * w * w * sc.s;
    }
}

// The square wave of unit amplitude: a rising edge −1 → 1 on [kT, kT + rise], a falling
// one 1 → −1 on [kT + T/2, kT + T/2 + rise]. Returns w, ẇ, ẅ.
Smoothstep unitSquare(double period, double rise, double t) {
    double tau = std::fmod(t, period);
    if (tau < 0.0) tau += period;
    const bool rising = tau < 0.5 * period;
    const double sign = rising ? 1.0 : -1.0;
    const Smoothstep e = smoothstep((rising ? tau : tau - 0.5 * period) / rise);
    return {-sign + 2.0 * sign * e.s, 2.0 * sign * e.ds / rise, 2.0 * sign * e.dds / (rise * rise)};
}

}  // namespace

std::string_view toString(ReferenceKind k) {
    return kReferenceNames.nameOf(k);
}

bool parseReference(std::string_view s, ReferenceKind& out) {
    return kReferenceNames.parse(s, out);
}

Smoothstep smoothstep(double u) {
    if (u <= 0.0) return {0.0, 0.0, 0.0};
    if (u >= 1.0) return {1.0, 0.0, 0.0};
    const double u2 = u * u;
    const double v = 1.0 - u;
    return {u2 * u * (10.0 - 15.0 * u + 6.0 * u2), 30.0 * u2 * v * v,
            60.0 * u * v * (1.0 - 2.0 * u)};
}

std::span<const Field<ReferenceParams>> ReferenceParams::fields() {
    constexpr double pi = std::numbers::pi;
    static const std::array<Field<ReferenceParams>, 6> table{{
        field<&ReferenceParams::amplitude1>({.name = "amplitude1",
                                             .symbol = "A₁",
                                             .label = "joint 1 amplitude",
                                             .unit = "rad",
                                             .range = {.min = 0.0, .max = pi},
                                             .doc = "amplitude of joint 1 (sine, square, sines)"}),
        field<&ReferenceParams::amplitude2>({.name = "amplitude2",
                                             .symbol = "A₂",
                                             .label = "joint 2 amplitude",
                                             .unit = "rad",
                                             .range = {.min = 0.0, .max = pi},
                                             .doc = "amplitude of joint 2 (sine, square, sines)"}),
        field<&ReferenceParams::frequency>(
            {.name = "frequency",
             .symbol = "ω",
             .label = "frequency",
             .unit = "rad/s",
             .range = {.min = 0.0, .max = 100.0, .minOpen = true},
             .doc = "angular frequency; the square's period is 2π/ω"}),
        field<&ReferenceParams::riseTime>({.name = "riseTime",
                                           .label = "edge duration",
                                           .unit = "s",
                                           .range = {.min = 0.0, .max = 100.0, .minOpen = true},
                                           .doc = "duration of each quintic edge (square, step)"}),
        field<&ReferenceParams::step1>({.name = "step1",
                                        .label = "joint 1 target",
                                        .unit = "rad",
                                        .range = {.min = -pi, .max = pi},
                                        .doc = "target of joint 1 (step)"}),
        field<&ReferenceParams::step2>({.name = "step2",
                                        .label = "joint 2 target",
                                        .unit = "rad",
                                        .range = {.min = -pi, .max = pi},
                                        .doc = "target of joint 2 (step)"}),
    }};
    return table;
}

std::span<const ChoiceField<ReferenceParams>> ReferenceParams::choices() {
    static const std::array<ChoiceField<ReferenceParams>, 1> table{{
        {"kind", "the desired trajectory q_d(t)", kReferenceNames.names(),
         [](const ReferenceParams& p) { return toString(p.kind); },
         [](ReferenceParams& p, std::string_view s) { return parseReference(s, p.kind); }, false,
         "trajectory", kReferenceNames.titles()},
    }};
    return table;
}

bool ReferenceParams::uses(std::string_view name) const {
    const bool step = kind == ReferenceKind::Step;
    if (name == "step1" || name == "step2") return step;
    if (name == "riseTime") return step || kind == ReferenceKind::Square;
    if (name == "amplitude1" || name == "amplitude2" || name == "frequency") return !step;
    return true;
}

void ReferenceParams::check(std::string_view section) const {
    // Two edges per period must not overlap, or the wave never reaches ±A.
    const double halfPeriod = std::numbers::pi / frequency;
    if (kind == ReferenceKind::Square && riseTime > halfPeriod) {
        const std::string name = qualified(section, "riseTime");
        std::string msg = name;
        msg += " = ";
        msg += number(riseTime);
        msg += ": must not exceed half the square's period, π/ω = ";
        msg += number(halfPeriod);
        msg += " s";
        throw ValidationError(name, msg);
    }
}

ReferenceSample evaluateReference(const ReferenceParams& p, double t) {
    return evaluateReference(p, t, Vec2::Zero());
}

ReferenceSample evaluateReference(const ReferenceParams& p, double t, const Vec2& start) {
    ReferenceSample r;
    const Vec2 amp(p.amplitude1, p.amplitude2);
    const double w = p.frequency;
    switch (p.kind) {
        case ReferenceKind::PaperSine:  // section V: q1d = sin t, q2d = cos t
        {
            const SinCos sc = SinCos::of(w * t);
            r.q = {amp[0] * sc.s, amp[1] * sc.c};
            r.dq = {amp[0] * w * sc.c, -amp[1] * w * sc.s};
            r.ddq = -w * w * r.q;
            break;
        }
        case ReferenceKind::Square: {
            const Smoothstep u = unitSquare(2.0 * std::numbers::pi / w, p.riseTime, t);
            r.q = u.s * amp;
            r.dq = u.ds * amp;
            r.ddq = u.dds * amp;
            break;
        }
        case ReferenceKind::Step: {
            const Smoothstep u = smoothstep(t / p.riseTime);
            const Vec2 jump = Vec2(p.step1, p.step2) - start;
            r.q = start + u.s * jump;
            r.dq = (u.ds / p.riseTime) * jump;
            r.ddq = (u.dds / (p.riseTime * p.riseTime)) * jump;
            break;
        }
        case ReferenceKind::SumOfSines:
            sumOfSines(amp[0], w, t, 0.0, r.q[0], r.dq[0], r.ddq[0]);
            sumOfSines(amp[1], w, t, kSinesPhase, r.q[1], r.dq[1], r.ddq[1]);
            break;
    }
    return r;
}

}  // namespace sa
