#pragma once
/// @file Nftsmc.h
/// The paper's nonsingular fast terminal sliding mode controller, eqs. (9), (12), (18).

#include "control/SurfaceLaw.h"

namespace sa {

/// NFTSMC on a nominal model: "nftsmc" on the exact one, "nftsmc-t2" on the type-2 fuzzy one.
class Nftsmc final : public SurfaceLaw<Nftsmc, &ControlParams::nftsmc> {
  public:
    Nftsmc(ControllerKind kind, const ControlParams& p, std::shared_ptr<const NominalModel> model);

    /// S = e + k₁|e|^α sign(e) + k₂|ė|^β sign(ė) for one joint, eq. (9).
    static double slidingSurface(const NftsmcParams& p, double e, double de);
    /// The error acceleration that keeps Ṡ = 0 (eq. 10 solved for ë):
    /// −(βk₂)⁻¹ |ė|^(2−β) (1 + αk₁|e|^(α−1)) sign(ė); finite everywhere since 2 − β > 0.
    static double equivalentErrorAcceleration(const NftsmcParams& p, double e, double de);
};

}  // namespace sa
