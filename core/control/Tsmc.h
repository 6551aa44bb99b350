#pragma once
/// @file Tsmc.h
/// Terminal sliding mode control, s = ė + b|e|^γ sign(e), 0 < γ < 1 (docs/model.md §4).

#include "control/SurfaceLaw.h"

namespace sa {

/// TSMC. Its equivalent control contains b γ |e|^(γ−1) ė, which is unbounded as e → 0
/// with ė ≠ 0: the singularity the paper's nonsingular surface removes. Here
/// |e|^(γ−1) is capped at maxSingular so the torque stays finite; the cap is a
/// visible parameter, and a trajectory crossing e = 0 fast still gets a torque spike.
class Tsmc final : public SurfaceLaw<Tsmc, &ControlParams::tsmc> {
  public:
    Tsmc(const ControlParams& p, std::shared_ptr<const NominalModel> model);

    /// s and ë_eq below together, on one power |e|^(γ−1) (|e|^γ = |e| |e|^(γ−1)).
    static JointSurface jointSurface(const TsmcParams& p, double e, double de);
};

}  // namespace sa
