#include "control/Sta.h"

#include <cmath>

namespace sa {

namespace {

double sign(double s) {
    return s > 0.0 ? 1.0 : (s < 0.0 ? -1.0 : 0.0);
}

}  // namespace

Sta::Sta(const ControlParams& p, std::shared_ptr<const NominalModel> model)
    : ModelBasedController(ControllerKind::Sta, p, std::move(model)) {}

Vec2 Sta::slidingSurface(const ControlParams& p, const ArmState& x, const ReferenceSample& r) {
    return (x.dq - r.dq) + p.linear.lambda * (x.q - r.q);
}

ControlOutput Sta::compute(const ArmState& x, const ReferenceSample& r, double) const {
    const ControlParams& p = params();
    const double k1 = p.sta.k1();
    const Vec2 de = x.dq - r.dq;
    const Vec2 s = slidingSurface(p, x, r);
    Vec2 u;
    for (int i = 0; i < 2; ++i) u(i) = -k1 * std::sqrt(std::abs(s(i))) * sign(s(i)) + v_(i);
    const NominalTerms m = model().evaluate(x.q, x.dq);
    ControlOutput out;
    out.sliding = s;
    out.equivalent = m.inertia * (r.ddq - p.linear.lambda * de) + m.coriolis + m.gravity;
    out.switching = m.inertia * u;  // the super-twisting part, continuous
    out.torque = out.equivalent + out.switching;
    return out;
}

void Sta::advance(const ArmState& x, const ReferenceSample& r, const Vec2&, double dt) {
    const Vec2 s = slidingSurface(params(), x, r);
    const double k2 = params().sta.k2();
    for (int i = 0; i < 2; ++i) v_(i) -= k2 * sign(s(i)) * dt;  // v̇ = −k₂ sign(s), explicit Euler
}

void Sta::loadState(std::span<const double> state) {
    expectStateSize(state, 2);
    v_ = Vec2(state[0], state[1]);
}

}  // namespace sa
