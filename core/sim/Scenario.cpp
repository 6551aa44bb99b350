#include "sim/Scenario.h"

#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "params/Number.h"

namespace sa {

std::span<const Field<InitialState>> InitialState::fields() {
    constexpr double pi = std::numbers::pi;
    static const std::array<Field<InitialState>, 4> table{{
        field<&InitialState::q1>({.name = "q1",
                                  .symbol = "q₁(0)",
                                  .label = "link 1 angle",
                                  .unit = "rad",
                                  .range = {.min = -pi, .max = pi},
                                  .doc = "initial angle of link 1 from the upward vertical",
                                  .needsReset = true}),
        field<&InitialState::q2>({.name = "q2",
                                  .symbol = "q₂(0)",
                                  .label = "link 2 angle",
                                  .unit = "rad",
                                  .range = {.min = -pi, .max = pi},
                                  .doc = "initial angle of link 2 from the upward vertical",
                                  .needsReset = true}),
        field<&InitialState::dq1>({.name = "dq1",
                                   .symbol = "q̇₁(0)",
                                   .label = "joint 1 velocity",
                                   .unit = "rad/s",
                                   .range = {.min = -100.0, .max = 100.0},
                                   .doc = "initial velocity of joint 1",
                                   .needsReset = true}),
        field<&InitialState::dq2>({.name = "dq2",
                                   .symbol = "q̇₂(0)",
                                   .label = "joint 2 velocity",
                                   .unit = "rad/s",
                                   .range = {.min = -100.0, .max = 100.0},
                                   .doc = "initial velocity of joint 2",
                                   .needsReset = true}),
    }};
    return table;
}

std::span<const Field<LoopParams>> LoopParams::fields() {
    static const std::array<Field<LoopParams>, 6> table{{
        field<&LoopParams::duration>({.name = "duration",
                                      .label = "run duration",
                                      .unit = "s",
                                      .range = {.min = 0.0, .max = 86400.0, .minOpen = true},
                                      .doc = "simulated time of one run"}),
        field<&LoopParams::rate>({.name = "rate",
                                  .label = "control rate",
                                  .unit = "Hz",
                                  .range = {.min = 1.0, .max = 100000.0},
                                  .doc = "control rate; the torque is held between steps",
                                  .needsReset = true}),
        field<&LoopParams::torqueLimit>(
            {.name = "torqueLimit",
             .label = "torque limit",
             .unit = "N·m",
             .range = {.min = 0.0, .max = 1.0e6},
             .doc = "actuator limit |Γ_i| per joint; 0 means unlimited"}),
        field<&LoopParams::settleWindow>({.name = "settleWindow",
                                          .label = "max-error window start",
                                          .unit = "s",
                                          .range = {.min = 0.0, .max = 86400.0},
                                          .doc = "start of the window for the max-error metric",
                                          .needsReset = true}),
        field<&LoopParams::settleTolerance>({.name = "settleTolerance",
                                             .label = "settling band",
                                             .unit = "rad",
                                             .range = {.min = 0.0, .max = 10.0, .minOpen = true},
                                             .doc = "error band for the settling time",
                                             .needsReset = true}),
        field<&LoopParams::divergeLimit>(
            {.name = "divergeLimit",
             .label = "divergence limit",
             .unit = "rad, rad/s",
             .range = {.min = 0.0, .max = 1.0e9, .minOpen = true},
             .doc = "the run stops when |q| or |q̇| of a joint exceeds this or turns non-finite"}),
    }};
    return table;
}

void LoopParams::check(std::string_view section) const {
    const double steps = duration * rate;
    if (steps > kMaxSteps || steps < 1.0) {
        const std::string name = qualified(section, "duration");
        std::string msg = name;
        msg += " = ";
        msg += number(duration);
        msg += " s: at ";
        msg += number(rate);
        msg += " Hz gives ";
        msg += number(steps);
        msg += " steps; must give from 1 to ";
        msg += number(kMaxSteps);
        throw ValidationError(name, msg);
    }
}

long LoopParams::stepCount() const {
    return std::lround(duration * rate);
}

std::string LoopParams::roundingNote() const {
    // The product's own rounding (steps · 2⁻⁵²) stays far below the tolerance.
    const double periods = duration * rate;
    if (std::abs(periods - std::round(periods)) <= 1e-6) return {};
    const long steps = stepCount();
    std::string note = "loop.duration = ";
    note += number(duration);
    note += " s at ";
    note += number(rate);
    note += " Hz is ";
    note += number(periods);
    note += " control periods; ran the nearest whole number, ";
    note += std::to_string(steps);
    note += " steps, to t = ";
    note += number(static_cast<double>(steps) / rate);
    note += " s";
    return note;
}

std::span<const Field<EventParams>> EventParams::fields() {
    static const std::array<Field<EventParams>, 2> table{{
        field<&EventParams::time>({.name = "time",
                                   .label = "event time",
                                   .unit = "s",
                                   .range = {.min = 0.0, .max = 86400.0},
                                   .doc = "when the payload is added (from the first control "
                                          "step at or after it)"}),
        field<&EventParams::payload>(
            {.name = "payload",
             .label = "payload",
             .unit = "kg",
             .range = {.min = 0.0, .max = 100.0},
             .doc = "mass added at the tip of link 2 of the plant only (the controller's model "
                    "keeps its m₂); q and q̇ carry on unchanged; 0 = no event"}),
    }};
    return table;
}

ArmParams plantArmAt(const Scenario& s, double t) {
    ArmParams p = perturbed(s.arm, s.uncertainty);
    if (s.event.payload != 0.0 && t >= s.event.time) p.m2 += s.event.payload;
    return p;
}

void validate(const Scenario& s) {
    forEachSection(
        s, [](std::string_view section, const auto& params) { sa::validate(params, section); });
}

}  // namespace sa
