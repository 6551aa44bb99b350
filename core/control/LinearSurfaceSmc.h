#pragma once
/// @file LinearSurfaceSmc.h
/// The law smc and fsmc share: a linear surface, the nominal model's equivalent control
/// and the reaching law of eq. (18). They differ only in the switching term.

#include "control/ModelBasedController.h"

namespace sa {

/// s = ė + λe, Γ = M̂(q̈d − λė) + Ĉq̇ + Ĝ − M̂[k₀₁ s + K w(s)], with w the switching
/// term a derived law supplies.
class LinearSurfaceSmc : public ModelBasedController {
  public:
    [[nodiscard]] ControlOutput compute(const ArmState& x, const ReferenceSample& r,
                                        double t) const final;

    /// The boundary layer in the units of this law's S: its value at e = φ, ė = 0, so
    /// every law's layer allows the same band of position error φ (controller.boundaryLayer).
    static double layerWidth(const ControlParams& p);

  protected:
    using ModelBasedController::ModelBasedController;

  private:
    /// w(s) of the reaching law for one joint, given the layer width in units of s.
    [[nodiscard]] virtual double switchingTerm(double s, double layer) const = 0;
};

}  // namespace sa
