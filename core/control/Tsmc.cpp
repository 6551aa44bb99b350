#include "control/Tsmc.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "control/ReachingLaw.h"

namespace sa {

Tsmc::Tsmc(const ControlParams& p, std::shared_ptr<const NominalModel> model)
    : params_(p), model_(std::move(model)) {
    if (!model_) throw std::invalid_argument("Tsmc: no nominal model");
}

double Tsmc::slidingSurface(const TsmcParams& p, double e, double de) {
    return de + p.b * signedPow(e, p.gamma);
}

double Tsmc::equivalentErrorAcceleration(const TsmcParams& p, double e, double de) {
    // ṡ = ë + b γ |e|^(γ−1) ė. At e = 0, pow gives +inf and the cap takes over.
    const double singular = std::min(std::pow(std::abs(e), p.gamma - 1.0), p.maxSingular);
    return -p.b * p.gamma * singular * de;
}

ControlOutput Tsmc::compute(const ArmState& x, const ReferenceSample& r, double) const {
    const TsmcParams& s = params_.tsmc;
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
