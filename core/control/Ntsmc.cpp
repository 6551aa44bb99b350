#include "control/Ntsmc.h"

#include <stdexcept>

#include "control/ReachingLaw.h"

namespace sa {

Ntsmc::Ntsmc(const ControlParams& p, std::shared_ptr<const NominalModel> model)
    : params_(p), model_(std::move(model)) {
    if (!model_) throw std::invalid_argument("Ntsmc: no nominal model");
}

double Ntsmc::slidingSurface(const NtsmcParams& p, double e, double de) {
    return e + signedPow(de, p.pq) / p.b;
}

double Ntsmc::equivalentErrorAcceleration(const NtsmcParams& p, double, double de) {
    // ṡ = ė + (p/q)/b |ė|^(p/q−1) ë = 0; ė = |ė| sign(ė) leaves |ė|^(2−p/q): no singularity.
    return -p.b / p.pq * signedPow(de, 2.0 - p.pq);
}

ControlOutput Ntsmc::compute(const ArmState& x, const ReferenceSample& r, double) const {
    const NtsmcParams& s = params_.ntsmc;
    const Vec2 e = x.q - r.q;
    const Vec2 de = x.dq - r.dq;
    ControlOutput out;
    Vec2 ddeEq;
    for (int i = 0; i < 2; ++i) {
        out.sliding(i) = slidingSurface(s, e(i), de(i));
        ddeEq(i) = equivalentErrorAcceleration(s, e(i), de(i));
    }
    const Mat2 M = model_->inertia(x.q);
    out.equivalent =
        M * (r.ddq + ddeEq) + model_->coriolisTimesVelocity(x.q, x.dq) + model_->gravity(x.q);
    const Vec2 w = switchingVector(params_.controller.switching, out.sliding,
                                   params_.controller.boundaryLayer);
    out.switching = -M * reachingLaw(params_.reaching, out.sliding, w, x);
    out.torque = out.equivalent + out.switching;
    return out;
}

}  // namespace sa
