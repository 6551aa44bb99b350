#include "dynamics/ArmModel.h"

#include <cmath>

namespace sa {

ArmModel::ArmModel(const ArmParams& p, CoriolisForm form) : p_(p), form_(form) {}

Mat2 ArmModel::inertia(const JointTrig& trig) const {
    const double a = p_.m2 * p_.l1 * p_.l2;
    // The paper writes M12 = a (sin q1 sin q2 + cos q1 cos q2) = a cos(q1 − q2).
    const double m12 = a * trig.cosDiff();
    Mat2 M;
    M << (p_.m1 + p_.m2) * p_.l1 * p_.l1, m12, m12, p_.m2 * p_.l2 * p_.l2;
    return M;
}

Mat2 ArmModel::coriolis(const JointTrig& trig, const Vec2& dq) const {
    const double a = p_.m2 * p_.l1 * p_.l2;
    // The paper's (cos q1 sin q2 − sin q1 cos q2) is sin(q2 − q1).
    const double s = a * -trig.sinDiff();
    // C12 = −a sin(q2 − q1) q̇2 (printed as the first "C11"). The Lagrangian gives
    // C21 = +a sin(q2 − q1) q̇1; the paper prints a minus sign (docs/model.md §1).
    const double c21 = (form_ == CoriolisForm::Correct ? s : -s) * dq(0);
    Mat2 C;
    C << 0.0, -s * dq(1), c21, 0.0;
    return C;
}

Vec2 ArmModel::gravity(const JointTrig& trig) const {
    return {-(p_.m1 + p_.m2) * p_.l1 * p_.g * trig.q1.s, -p_.m2 * p_.l2 * p_.g * trig.q2.s};
}

Vec2 ArmModel::acceleration(const ArmState& x, const Vec2& torque) const {
    return acceleration(x, JointTrig::of(x.q), torque);
}

double ArmModel::energy(const ArmState& x) const {
    const double kinetic = 0.5 * x.dq.dot(inertia(x.q) * x.dq);
    // Heights of the tips above the shoulder: y = l cos q (q from the upward vertical).
    const double potential =
        p_.g * ((p_.m1 + p_.m2) * p_.l1 * std::cos(x.q(0)) + p_.m2 * p_.l2 * std::cos(x.q(1)));
    return kinetic + potential;
}

std::pair<Vec2, Vec2> ArmModel::forwardKinematics(const Vec2& q) const {
    const Vec2 elbow(p_.l1 * std::sin(q(0)), p_.l1 * std::cos(q(0)));
    const Vec2 tip = elbow + Vec2(p_.l2 * std::sin(q(1)), p_.l2 * std::cos(q(1)));
    return {elbow, tip};
}

}  // namespace sa
