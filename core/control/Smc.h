#pragma once
/// @file Smc.h
/// Classic sliding mode control with a boundary layer (Slotine & Li).

#include <memory>

#include "control/Controller.h"

namespace sa {

/// SMC: s = ė + λe, Γ = M̂(q̈d − λė) + Ĉq̇ + Ĝ − M̂[k₀₁ s + K sw(s)].
class Smc final : public Controller {
  public:
    Smc(const ControlParams& p, std::shared_ptr<const NominalModel> model);

    [[nodiscard]] ControlOutput compute(const ArmState& x, const ReferenceSample& r,
                                        double t) const override;
    void setParams(const ControlParams& p) override { params_ = p; }
    [[nodiscard]] ControllerKind kind() const override { return ControllerKind::Smc; }

    /// The boundary layer in the units of this law's S: its value at e = φ, ė = 0, so
    /// every law's layer allows the same band of position error φ (controller.boundaryLayer).
    static double layerWidth(const ControlParams& p);

  private:
    ControlParams params_;
    std::shared_ptr<const NominalModel> model_;
};

}  // namespace sa
