#include "control/Nftsmc.h"

#include "control/ReachingLaw.h"

namespace sa {

Nftsmc::Nftsmc(ControllerKind kind, const ControlParams& p,
               std::shared_ptr<const NominalModel> model)
    : SurfaceLaw(kind, p, std::move(model)) {}

double Nftsmc::slidingSurface(const NftsmcParams& p, double e, double de) {
    return e + p.k1 * signedPow(e, p.alpha) + p.k2 * signedPow(de, p.beta);  // eq. (9)
}

double Nftsmc::equivalentErrorAcceleration(const NftsmcParams& p, double e, double de) {
    // Ṡ = 0 in eq. (10) with ė = |ė| sign(ė) divided by βk₂|ė|^(β−1): the bracket of eq. (12).
    const double fast = 1.0 + p.alpha * p.k1 * absPow(std::abs(e), p.alpha - 1.0);
    return -signedPow(de, 2.0 - p.beta) * fast / (p.beta * p.k2);
}

}  // namespace sa
