#pragma once
/// @file AnalyticPlant.h
/// The arm simulated by classic fourth-order Runge–Kutta on the analytic model (eq. 4).

#include <string_view>

#include "dynamics/ArmModel.h"
#include "dynamics/Plant.h"

namespace sa {

/// RK4 on ArmModel with step h = dt / substeps. With CoriolisForm::Correct it is the
/// "analytic" plant; with CoriolisForm::AsPrinted it integrates the paper's printed
/// equations literally (the "paper" plant), which gain energy without torque (docs/model.md §1).
class AnalyticPlant final : public Plant {
  public:
    /// Throws ValidationError ("plant.substeps") unless 1 ≤ substeps ≤ 100.
    AnalyticPlant(const ArmParams& arm, CoriolisForm form, int substeps = 1);

    void reset(const ArmState& x) override { x_ = x; }
    /// Holds Γ for dt, in `substeps` RK4 steps; allocates nothing.
    void advance(const Vec2& torque, double dt) override;
    [[nodiscard]] ArmState state() const override { return x_; }
    /// (q1, q2, q̇1, q̇2): RK4 keeps nothing else between steps.
    [[nodiscard]] std::vector<double> saveState() const override;
    void loadState(std::span<const double> state) override;
    void setArm(const ArmParams& p) override { model_ = ArmModel(p, model_.coriolisForm()); }
    /// Friction enters the state derivative, so every RK4 stage evaluates it at its own rates.
    void setFriction(const FrictionParams& f) override { friction_ = JointFriction(f); }
    /// "analytic", or "paper (as printed)" for the printed Coriolis sign.
    [[nodiscard]] std::string_view name() const override;

    [[nodiscard]] const ArmModel& model() const { return model_; }
    [[nodiscard]] int substeps() const { return substeps_; }

  private:
    template <bool WithFriction>
    void integrate(const Vec2& torque, double dt);

    ArmModel model_;
    JointFriction friction_;
    int substeps_;
    ArmState x_;
};

}  // namespace sa
