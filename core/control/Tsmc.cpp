#include "control/Tsmc.h"

#include <algorithm>
#include <cmath>

#include "control/ReachingLaw.h"

namespace sa {

Tsmc::Tsmc(const ControlParams& p, std::shared_ptr<const NominalModel> model)
    : ModelBasedController(ControllerKind::Tsmc, p, std::move(model)) {}

double Tsmc::slidingSurface(const TsmcParams& p, double e, double de) {
    return de + p.b * signedPow(e, p.gamma);
}

double Tsmc::equivalentErrorAcceleration(const TsmcParams& p, double e, double de) {
    // ṡ = ë + b γ |e|^(γ−1) ė. At e = 0, pow gives +inf and the cap takes over.
    const double singular = std::min(std::pow(std::abs(e), p.gamma - 1.0), p.maxSingular);
    return -p.b * p.gamma * singular * de;
}

double Tsmc::layerWidth(const ControlParams& p) {
    return slidingSurface(p.tsmc, p.controller.boundaryLayer, 0.0);
}

ControlOutput Tsmc::compute(const ArmState& x, const ReferenceSample& r, double) const {
    return perJointSlidingMode<Tsmc>(params().tsmc, params(), model(), x, r);
}

}  // namespace sa
