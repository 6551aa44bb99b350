#pragma once
/// @file ArmModel.h
/// The analytic model M(q) q̈ + C(q, q̇) q̇ + G(q) = Γ of the two-link arm (eq. 4).

#include "dynamics/ArmParams.h"
#include "dynamics/JointTrig.h"
#include "dynamics/Types.h"

namespace sa {

/// Which Coriolis matrix to use (NOTES §1).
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
    [[nodiscard]] Mat2 inertia(const Vec2& q) const;
    /// Coriolis and centrifugal matrix C(q, q̇).
    [[nodiscard]] Mat2 coriolis(const Vec2& q, const Vec2& dq) const;
    /// Gravity vector G(q).
    [[nodiscard]] Vec2 gravity(const Vec2& q) const;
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

}  // namespace sa
