#include "control/ComputedTorque.h"

#include <stdexcept>

namespace sa {

ComputedTorque::ComputedTorque(const ControlParams& p, std::shared_ptr<const NominalModel> model)
    : params_(p.ctc), model_(std::move(model)) {
    if (!model_) throw std::invalid_argument("ComputedTorque: no nominal model");
}

ControlOutput ComputedTorque::compute(const ArmState& x, const ReferenceSample& r, double) const {
    const Vec2 e = x.q - r.q;
    const Vec2 de = x.dq - r.dq;
    ControlOutput out;
    out.sliding = de + (params_.kp / params_.kd) * e;
    out.equivalent = model_->inertia(x.q) * (r.ddq - params_.kd * de - params_.kp * e) +
                     model_->coriolisTimesVelocity(x.q, x.dq) + model_->gravity(x.q);
    out.switching.setZero();
    out.torque = out.equivalent;
    return out;
}

}  // namespace sa
