#include "control/Smc.h"

#include <stdexcept>

#include "control/ReachingLaw.h"

namespace sa {

Smc::Smc(const ControlParams& p, std::shared_ptr<const NominalModel> model)
    : params_(p), model_(std::move(model)) {
    if (!model_) throw std::invalid_argument("Smc: no nominal model");
}

ControlOutput Smc::compute(const ArmState& x, const ReferenceSample& r, double) const {
    const double lambda = params_.linear.lambda;
    const Vec2 e = x.q - r.q;
    const Vec2 de = x.dq - r.dq;
    ControlOutput out;
    out.sliding = de + lambda * e;
    const Mat2 M = model_->inertia(x.q);
    // ṡ = ë + λė = 0 gives ë = −λė.
    out.equivalent =
        M * (r.ddq - lambda * de) + model_->coriolisTimesVelocity(x.q, x.dq) + model_->gravity(x.q);
    const Vec2 w = switchingVector(params_.controller.switching, out.sliding,
                                   params_.controller.boundaryLayer);
    out.switching = -M * reachingLaw(params_.reaching, out.sliding, w, x);
    out.torque = out.equivalent + out.switching;
    return out;
}

}  // namespace sa
