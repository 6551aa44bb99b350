#pragma once
/// @file ArmModel.h
/// The analytic model M(q) q̈ + C(q, q̇) q̇ + G(q) = Γ of the two-link arm (eq. 4).

#include "dynamics/ArmParams.h"
#include "dynamics/Types.h"
#include "math/JointTrig.h"

namespace sa {

/// Which Coriolis matrix to use (docs/model.md §1).
enum class CoriolisForm {
    Correct,    ///< from the Lagrangian: C21 = +a sin(q2 − q1) q̇1; conserves energy
    AsPrinted,  ///< the paper's printed C21 = −a sin(q2 − q1) q̇1; gains energy without torque
};

/// M, C, G of the paper's arm in absolute angles measured from the upward vertical.
class ArmModel {
  public:
    explicit ArmModel(const ArmParams& p = {}, CoriolisForm form = CoriolisForm::Correct);

    [[nodiscard]] const ArmParams& params() const { return p_; }
    [[nodiscard]] CoriolisForm coriolisForm() const { return form_; }

    /// Inertia matrix M(q), symmetric positive definite.
    [[nodiscard]] Mat2 inertia(const Vec2& q) const { return inertia(JointTrig::of(q)); }
    /// Coriolis and centrifugal matrix C(q, q̇).
    [[nodiscard]] Mat2 coriolis(const Vec2& q, const Vec2& dq) const {
        return coriolis(JointTrig::of(q), dq);
    }
    /// Gravity vector G(q).
    [[nodiscard]] Vec2 gravity(const Vec2& q) const { return gravity(JointTrig::of(q)); }
    /// M, C and G with sin and cos of q given (trig must be those of q): a caller that needs
    /// more than one of them takes the joints' sines once.
    [[nodiscard]] Mat2 inertia(const JointTrig& trig) const;
    [[nodiscard]] Mat2 coriolis(const JointTrig& trig, const Vec2& dq) const;
    [[nodiscard]] Vec2 gravity(const JointTrig& trig) const;
    /// Joint accelerations q̈ = M⁻¹ (Γ − C q̇ − G) under generalized force Γ.
    [[nodiscard]] Vec2 acceleration(const ArmState& x, const Vec2& torque) const;
    /// The same with sin and cos of x.q given (trig must be those of x.q).
    [[nodiscard]] Vec2 acceleration(const ArmState& x, const JointTrig& trig,
                                    const Vec2& torque) const;
    /// Total mechanical energy T + V (J); V = 0 with both links horizontal.
    [[nodiscard]] double energy(const ArmState& x) const;
    /// Cartesian positions of the elbow and the tip in the arm's plane (x right, y up), m.
    [[nodiscard]] std::pair<Vec2, Vec2> forwardKinematics(const Vec2& q) const;

  private:
    ArmParams p_;
    CoriolisForm form_;
};

inline Vec2 ArmModel::acceleration(const ArmState& x, const JointTrig& trig,
                                   const Vec2& torque) const {
    // q̈ = M⁻¹ (Γ − G − C q̇) with inertia(), coriolis() and gravity() written out on the
    // given sines. Inline: RK4 calls it four times per step, each stage waiting on the last.
    // C11 = C22 = 0 and C q̇ = (−s q̇2², ±s q̇1²), s = a sin(q2 − q1) (± by the Coriolis form),
    // so q̈ = M⁻¹ (Γ − G) + s M⁻¹ (q̇2², ∓q̇1²): everything but the squares of q̇ comes from q
    // alone, and the stages' chain through q̇ is a few operations long.
    const double a = p_.m2 * p_.l1 * p_.l2;
    const double m11 = (p_.m1 + p_.m2) * p_.l1 * p_.l1, m12 = a * trig.cosDiff();
    const double m22 = p_.m2 * p_.l2 * p_.l2;
    const double s = a * -trig.sinDiff();                             // a sin(q2 − q1)
    const double sign = form_ == CoriolisForm::Correct ? 1.0 : -1.0;  // of C21 (docs/model.md §1)
    const double r0 = torque(0) + (p_.m1 + p_.m2) * p_.l1 * p_.g * trig.q1.s;  // Γ1 − G1
    const double r1 = torque(1) + p_.m2 * p_.l2 * p_.g * trig.q2.s;            // Γ2 − G2
    // M is 2×2 symmetric positive definite: its explicit inverse.
    const double invDet = 1.0 / (m11 * m22 - m12 * m12);
    const double ks = invDet * s;
    const double w0 = x.dq(0) * x.dq(0), w1 = x.dq(1) * x.dq(1);
    return packed(invDet * (m22 * r0 - m12 * r1) + (ks * m22 * w1 + ks * sign * m12 * w0),
                  invDet * (m11 * r1 - m12 * r0) - (ks * sign * m11 * w0 + ks * m12 * w1));
}

}  // namespace sa
