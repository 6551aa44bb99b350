#include "control/ComputedTorque.h"

namespace sa {

ComputedTorque::ComputedTorque(const ControlParams& p, std::shared_ptr<const NominalModel> model)
    : ModelBasedController(ControllerKind::Ctc, p, std::move(model)) {}

ControlOutput ComputedTorque::compute(const ArmState& x, const ReferenceSample& r, double) const {
    const CtcParams& g = params().ctc;
    const NominalModel& m = model();
    const Vec2 e = x.q - r.q;
    const Vec2 de = x.dq - r.dq;
    ControlOutput out;
    out.sliding = de + (g.kp / g.kd) * e;
    const NominalTerms t = m.evaluate(x.q, x.dq);
    out.equivalent = t.inertia * (r.ddq - g.kd * de - g.kp * e) + t.coriolis + t.gravity;
    out.switching.setZero();
    out.torque = out.equivalent;
    return out;
}

}  // namespace sa
