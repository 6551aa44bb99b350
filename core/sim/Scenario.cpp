#include "sim/Scenario.h"

#include <array>
#include <numbers>
#include <string>

#include "sim/Number.h"

namespace sa {

std::span<const Field<InitialState>> InitialState::fields() {
    constexpr double pi = std::numbers::pi;
    static const std::array<Field<InitialState>, 4> table{{
        field<&InitialState::q1>({"q1",
                                  "q₁(0)",
                                  "rad",
                                  {-pi, pi},
                                  "initial angle of link 1 from the upward vertical",
                                  false,
                                  true}),
        field<&InitialState::q2>({"q2",
                                  "q₂(0)",
                                  "rad",
                                  {-pi, pi},
                                  "initial angle of link 2 from the upward vertical",
                                  false,
                                  true}),
        field<&InitialState::dq1>(
            {"dq1", "q̇₁(0)", "rad/s", {-100.0, 100.0}, "initial velocity of joint 1", false, true}),
        field<&InitialState::dq2>(
            {"dq2", "q̇₂(0)", "rad/s", {-100.0, 100.0}, "initial velocity of joint 2", false, true}),
    }};
    return table;
}

std::span<const Field<LoopParams>> LoopParams::fields() {
    static const std::array<Field<LoopParams>, 6> table{{
        field<&LoopParams::duration>(
            {"duration", "", "s", {0.0, 86400.0, true, false}, "simulated time of one run"}),
        field<&LoopParams::rate>({"rate",
                                  "",
                                  "Hz",
                                  {1.0, 100000.0},
                                  "control rate; the torque is held between steps",
                                  false,
                                  true}),
        field<&LoopParams::torqueLimit>({"torqueLimit",
                                         "",
                                         "N·m",
                                         {0.0, 1.0e6},
                                         "actuator limit |Γ_i| per joint; 0 means unlimited"}),
        field<&LoopParams::settleWindow>({"settleWindow",
                                          "",
                                          "s",
                                          {0.0, 86400.0},
                                          "start of the window for the max-error metric",
                                          false,
                                          true}),
        field<&LoopParams::settleTolerance>({"settleTolerance",
                                             "",
                                             "rad",
                                             {0.0, 10.0, true, false},
                                             "error band for the settling time",
                                             false,
                                             true}),
        field<&LoopParams::divergeLimit>(
            {"divergeLimit",
             "",
             "rad, rad/s",
             {0.0, 1.0e9, true, false},
             "the run stops when |q| or |q̇| of a joint exceeds this or turns non-finite"}),
    }};
    return table;
}

void LoopParams::check(std::string_view section) const {
    const double steps = duration * rate;
    if (steps > kMaxSteps || steps < 1.0) {
        const std::string name = qualified(section, "duration");
        std::string msg = name;
        msg += " = ";
        msg += detail::number(duration);
        msg += " s: at ";
        msg += detail::number(rate);
        msg += " Hz gives ";
        msg += detail::number(steps);
        msg += " steps; must give from 1 to ";
        msg += detail::number(kMaxSteps);
        throw ValidationError(name, msg);
    }
}

void validate(const Scenario& s) {
    forEachSection(
        s, [](std::string_view section, const auto& params) { sa::validate(params, section); });
}

}  // namespace sa
