#pragma once
/// @file Ntsmc.h
/// Nonsingular terminal sliding mode control (Feng, Yu, Man 2002).

#include "control/SurfaceLaw.h"

namespace sa {

/// NTSMC: s = e + (1/b)|ė|^(p/q) sign(ė), 1 < p/q < 2;
/// Γeq = M̂[q̈d − b (q/p)|ė|^(2−p/q) sign(ė)] + Ĉq̇ + Ĝ, reaching law of eq. (18).
class Ntsmc final : public SurfaceLaw<Ntsmc, &ControlParams::ntsmc> {
  public:
    Ntsmc(const ControlParams& p, std::shared_ptr<const NominalModel> model);

    /// s and ë_eq below together, on one power |ė|^(2−p/q) (|ė|^(p/q) = ė² / |ė|^(2−p/q)).
    static JointSurface jointSurface(const NtsmcParams& p, double e, double de);
};

}  // namespace sa
