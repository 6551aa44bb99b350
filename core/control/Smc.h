#pragma once
/// @file Smc.h
/// Classic sliding mode control with a boundary layer (Slotine & Li).

#include "control/LinearSurfaceSmc.h"

namespace sa {

/// SMC: the linear-surface law with w = sw(s), the switching function controller.switching
/// (sign, sat or tanh) over the boundary layer λφ.
class Smc final : public LinearSurfaceSmc {
  public:
    Smc(const ControlParams& p, std::shared_ptr<const NominalModel> model);

  private:
    [[nodiscard]] double switchingTerm(double s, double layer) const override;
};

}  // namespace sa
