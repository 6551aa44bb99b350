#include "control/Ntsmc.h"

#include "control/ReachingLaw.h"

namespace sa {

Ntsmc::Ntsmc(const ControlParams& p, std::shared_ptr<const NominalModel> model)
    : ModelBasedController(ControllerKind::Ntsmc, p, std::move(model)) {}

double Ntsmc::slidingSurface(const NtsmcParams& p, double e, double de) {
    return e + signedPow(de, p.pq) / p.b;
}

double Ntsmc::equivalentErrorAcceleration(const NtsmcParams& p, double, double de) {
    // ṡ = ė + (p/q)/b |ė|^(p/q−1) ë = 0; ė = |ė| sign(ė) leaves |ė|^(2−p/q): no singularity.
    return -p.b / p.pq * signedPow(de, 2.0 - p.pq);
}

double Ntsmc::layerWidth(const ControlParams& p) {
    return slidingSurface(p.ntsmc, p.controller.boundaryLayer, 0.0);
}

ControlOutput Ntsmc::compute(const ArmState& x, const ReferenceSample& r, double) const {
    return perJointSlidingMode<Ntsmc>(params().ntsmc, params(), model(), x, r);
}

}  // namespace sa
