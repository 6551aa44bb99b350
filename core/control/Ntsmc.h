#pragma once
/// @file Ntsmc.h
/// Nonsingular terminal sliding mode control (Feng, Yu, Man 2002).

#include "control/ModelBasedController.h"
#include "control/ReachingLaw.h"

namespace sa {

/// NTSMC: s = e + (1/b)|ė|^(p/q) sign(ė), 1 < p/q < 2;
/// Γeq = M̂[q̈d − b (q/p)|ė|^(2−p/q) sign(ė)] + Ĉq̇ + Ĝ, reaching law of eq. (18).
class Ntsmc final : public ModelBasedController {
  public:
    Ntsmc(const ControlParams& p, std::shared_ptr<const NominalModel> model);

    [[nodiscard]] ControlOutput compute(const ArmState& x, const ReferenceSample& r,
                                        double t) const override;

    /// s and ë_eq below together, on one power |ė|^(2−p/q) (|ė|^(p/q) = ė² / |ė|^(2−p/q)).
    static JointSurface jointSurface(const NtsmcParams& p, double e, double de);
    /// s = e + (1/b)|ė|^(p/q) sign(ė) for one joint.
    static double slidingSurface(const NtsmcParams& p, double e, double de);
    /// The error acceleration that keeps ṡ = 0: −b (q/p)|ė|^(2−p/q) sign(ė).
    static double equivalentErrorAcceleration(const NtsmcParams& p, double e, double de);
    /// The boundary layer in the units of this law's S: its value at e = φ, ė = 0, so
    /// every law's layer allows the same band of position error φ (controller.boundaryLayer).
    static double layerWidth(const ControlParams& p);
};

}  // namespace sa
