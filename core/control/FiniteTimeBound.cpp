#include "control/FiniteTimeBound.h"

#include <cmath>
#include <limits>

#include "control/Nftsmc.h"

namespace sa {

FiniteTimeBound finiteTimeBound(const NftsmcParams& surface, const ReachingParams& reaching,
                                double e0, double de0) {
    FiniteTimeBound b;
    const double s0 = Nftsmc::slidingSurface(surface, e0, de0);
    b.v0 = 0.5 * s0 * s0;  // eq. (16)
    // eq. (21)–(22): the factor βk₂|ė|^(β−1) of the reaching law (15), frozen at t = 0.
    const double rate = surface.beta * surface.k2 * std::pow(std::abs(de0), surface.beta - 1.0);
    b.beta1 = 2.0 * reaching.k01 * rate;
    b.beta2 = std::sqrt(2.0) * reaching.k02 * rate;
    if (s0 == 0.0) {
        b.tc = 0.0;
        b.finite = true;
        b.note = "S(0) = 0: the state starts on the sliding surface";
        return b;
    }
    if (!(b.beta1 > 0.0) || !(b.beta2 > 0.0)) {
        b.tc = std::numeric_limits<double>::infinity();
        b.finite = false;
        b.note =
            "no finite bound: beta1 and beta2 carry |de|^(beta-1), which vanishes at de = 0, so "
            "the reaching law (15) gives dS/dt = 0 there and (23) cannot be integrated";
        return b;
    }
    // eq. (23) integrated from V(0) down to 0
    b.tc = 2.0 / b.beta1 * std::log((b.beta1 * std::sqrt(b.v0) + b.beta2) / b.beta2);
    b.finite = std::isfinite(b.tc);
    b.note =
        "bound of eq. (23) with |de|^(beta-1) frozen at its initial value; |de| changes while "
        "reaching, so this is an estimate, not a guarantee, wherever |de| shrinks";
    return b;
}

}  // namespace sa
