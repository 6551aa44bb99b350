#include "dynamics/AnalyticPlant.h"

namespace sa {

AnalyticPlant::AnalyticPlant(const ArmParams& arm, CoriolisForm form, int substeps)
    : model_(arm, form), substeps_(substeps) {
    checkRange("plant", findField<PlantParams>("substeps")->info, substeps);
}

void AnalyticPlant::advance(const Vec2& torque, double dt) {
    const double h = dt / substeps_;
    // The state derivative of ẋ = (q̇, q̈(x, Γ)); Γ is held constant over the period.
    const auto f = [&](const ArmState& x) {
        return ArmState{x.dq, model_.acceleration(x, torque)};
    };
    const auto along = [](const ArmState& x, const ArmState& d, double s) {
        return ArmState{x.q + s * d.q, x.dq + s * d.dq};
    };
    for (int i = 0; i < substeps_; ++i) {
        const ArmState k1 = f(x_);
        const ArmState k2 = f(along(x_, k1, 0.5 * h));
        const ArmState k3 = f(along(x_, k2, 0.5 * h));
        const ArmState k4 = f(along(x_, k3, h));
        x_.q += (h / 6.0) * (k1.q + 2.0 * k2.q + 2.0 * k3.q + k4.q);
        x_.dq += (h / 6.0) * (k1.dq + 2.0 * k2.dq + 2.0 * k3.dq + k4.dq);
    }
}

std::string_view AnalyticPlant::name() const {
    return model_.coriolisForm() == CoriolisForm::Correct ? "analytic" : "paper (as printed)";
}

}  // namespace sa
