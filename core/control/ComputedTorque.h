#pragma once
/// @file ComputedTorque.h
/// Computed-torque control with a PD outer loop.

#include "control/ModelBasedController.h"

namespace sa {

/// CTC: Γ = M̂(q̈d − k_d ė − k_p e) + Ĉq̇ + Ĝ. On the exact model ë = −k_d ė − k_p e.
/// It has no switching part; as its "sliding variable" it reports ė + (k_p/k_d) e
/// for display alongside the sliding-mode laws.
class ComputedTorque final : public ModelBasedController {
  public:
    ComputedTorque(const ControlParams& p, std::shared_ptr<const NominalModel> model);

    [[nodiscard]] ControlOutput compute(const ArmState& x, const ReferenceSample& r,
                                        double t) const override;
};

}  // namespace sa
