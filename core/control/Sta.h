#pragma once
/// @file Sta.h
/// The super-twisting algorithm (Levant 1993; Moreno and Osorio 2012 for the Lyapunov
/// certificate of its gains) on the linear surface s = ė + λe (docs/model.md §6).

#include "control/ModelBasedController.h"

namespace sa {

/// STA: Γ = M̂(q̈d − λė + u) + Ĉq̇ + Ĝ with u = −k₁|s|^½ sign(s) + v and v̇ = −k₂ sign(s)
/// per joint; on the plant ṡ = u + D, so the STA drives s and ṡ to 0 in finite time when
/// |Ḋ| ≤ L. Continuous control, no boundary layer: controller.switching does not apply.
/// The integral v is the law's state: advance() integrates it, reset() clears it.
class Sta final : public ModelBasedController {
  public:
    Sta(const ControlParams& p, std::shared_ptr<const NominalModel> model);

    [[nodiscard]] ControlOutput compute(const ArmState& x, const ReferenceSample& r,
                                        double t) const override;
    void advance(const ArmState& x, const ReferenceSample& r, const Vec2& applied,
                 double dt) override;
    void reset() override { v_.setZero(); }
    [[nodiscard]] Vec2 stateNorm() const override { return v_.cwiseAbs(); }
    /// (v₁, v₂).
    [[nodiscard]] std::vector<double> saveState() const override { return {v_(0), v_(1)}; }
    void loadState(std::span<const double> state) override;

    /// The integral term v per joint, rad/s².
    [[nodiscard]] const Vec2& integral() const { return v_; }
    /// s = ė + λe per joint.
    static Vec2 slidingSurface(const ControlParams& p, const ArmState& x, const ReferenceSample& r);

  private:
    Vec2 v_ = Vec2::Zero();
};

}  // namespace sa
