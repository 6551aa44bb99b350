#pragma once
/// @file Tsmc.h
/// Terminal sliding mode control, s = ė + b|e|^γ sign(e), 0 < γ < 1 (docs/model.md §4).

#include "control/ModelBasedController.h"
#include "control/ReachingLaw.h"

namespace sa {

/// TSMC. Its equivalent control contains b γ |e|^(γ−1) ė, which is unbounded as e → 0
/// with ė ≠ 0: the singularity the paper's nonsingular surface removes. Here
/// |e|^(γ−1) is capped at maxSingular so the torque stays finite; the cap is a
/// visible parameter, and a trajectory crossing e = 0 fast still gets a torque spike.
class Tsmc final : public ModelBasedController {
  public:
    Tsmc(const ControlParams& p, std::shared_ptr<const NominalModel> model);

    [[nodiscard]] ControlOutput compute(const ArmState& x, const ReferenceSample& r,
                                        double t) const override;

    /// s and ë_eq below together, on one power |e|^(γ−1) (|e|^γ = |e| |e|^(γ−1)).
    static JointSurface jointSurface(const TsmcParams& p, double e, double de);
    /// s = ė + b|e|^γ sign(e) for one joint.
    static double slidingSurface(const TsmcParams& p, double e, double de);
    /// The error acceleration that keeps ṡ = 0: −b γ min(|e|^(γ−1), maxSingular) ė.
    static double equivalentErrorAcceleration(const TsmcParams& p, double e, double de);
    /// The boundary layer in the units of this law's S: its value at e = φ, ė = 0, so
    /// every law's layer allows the same band of position error φ (controller.boundaryLayer).
    static double layerWidth(const ControlParams& p);
};

}  // namespace sa
