#include "dynamics/AnalyticPlant.h"

#include <stdexcept>
#include <string>

namespace sa {

AnalyticPlant::AnalyticPlant(const ArmParams& arm, CoriolisForm form, int substeps)
    : model_(arm, form), substeps_(substeps) {
    validate(PlantParams{.substeps = substeps}, "plant");
}

void AnalyticPlant::advance(const Vec2& torque, double dt) {
    // Without friction the step is the frictionless one to the bit (no + 0 on the torque).
    if (friction_.active())
        integrate<true>(torque, dt);
    else
        integrate<false>(torque, dt);
}

template <bool WithFriction>
void AnalyticPlant::integrate(const Vec2& torque, double dt) {
    const double h = dt / substeps_;
    for (int i = 0; i < substeps_; ++i) {
        // The state derivative of ẋ = (q̇, q̈(x, Γ)); Γ is held constant over the period.
        // The stages lie within h |q̇| of the start: their sines are the start's, shifted.
        const JointTrig trig = JointTrig::of(x_.q);
        const auto f = [&](const ArmState& x, const JointTrig& tr) {
            if constexpr (WithFriction)
                return ArmState{x.dq, model_.acceleration(x, tr, torque + friction_.force(x.dq))};
            else
                return ArmState{x.dq, model_.acceleration(x, tr, torque)};
        };
        const auto stage = [&](const ArmState& d, double s) {
            const Vec2 dq = s * d.q;
            const ArmState x{x_.q + dq, x_.dq + s * d.dq};
            return f(x, trig.shifted(x_.q, dq));
        };
        const ArmState k1 = f(x_, trig);
        const ArmState k2 = stage(k1, 0.5 * h);
        const ArmState k3 = stage(k2, 0.5 * h);
        const ArmState k4 = stage(k3, h);
        x_.q += (h / 6.0) * (k1.q + 2.0 * k2.q + 2.0 * k3.q + k4.q);
        x_.dq += (h / 6.0) * (k1.dq + 2.0 * k2.dq + 2.0 * k3.dq + k4.dq);
    }
}

std::vector<double> AnalyticPlant::saveState() const {
    return {x_.q(0), x_.q(1), x_.dq(0), x_.dq(1)};
}

void AnalyticPlant::loadState(std::span<const double> state) {
    if (state.size() != 4)
        throw std::invalid_argument("analytic plant: a state of " + std::to_string(state.size()) +
                                    " numbers, expected 4");
    x_ = {Vec2(state[0], state[1]), Vec2(state[2], state[3])};
}

std::string_view AnalyticPlant::name() const {
    return model_.coriolisForm() == CoriolisForm::Correct ? "analytic" : "paper (as printed)";
}

}  // namespace sa
