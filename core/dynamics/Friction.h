#pragma once
/// @file Friction.h
/// Viscous and Coulomb friction in the arm's two revolute joints, the same on every plant
/// (docs/model.md §10).

#include <algorithm>
#include <span>
#include <string_view>

#include "math/Vec.h"
#include "params/Param.h"

namespace sa {

/// Friction at each joint against its own rate (the shoulder's q̇₁, the elbow's q̇₂ − q̇₁).
/// The defaults are the paper's frictionless arm.
struct FrictionParams {
    double viscous = 0.0;     ///< N·m·s/rad, b of τ_f = −b ω
    double coulomb = 0.0;     ///< N·m, c of τ_f = −c sat(ω/v₀)
    double smoothing = 0.01;  ///< rad/s, v₀: below it the Coulomb term is a damper c/v₀

    static std::span<const Field<FrictionParams>> fields();
    static std::span<const ChoiceField<FrictionParams>> choices() { return {}; }
    void check(std::string_view) const {}
    /// False for the smoothing without Coulomb friction.
    [[nodiscard]] bool uses(std::string_view name) const {
        return name != "smoothing" || coulomb > 0.0;
    }
    [[nodiscard]] bool active() const { return viscous != 0.0 || coulomb != 0.0; }

    bool operator==(const FrictionParams&) const = default;
};

/// The friction law of FrictionParams with its factors worked out once, as both plants take
/// it: at each joint turning at ω, φ(ω) = −b ω − c sat(ω/v₀) with sat(x) = max(−1, min(1, x)),
/// that is −b ω − clamp((c/v₀) ω, −c, c): a multiply and a clamp, no square root and no
/// division (RK4 evaluates it at every stage).
class JointFriction {
  public:
    /// No friction.
    JointFriction() = default;
    explicit JointFriction(const FrictionParams& f)
        : viscous_(f.viscous),
          coulomb_(f.coulomb),
          slope_(f.coulomb / f.smoothing),
          active_(f.active()) {}

    /// False for the frictionless joints, which the plants then skip entirely.
    [[nodiscard]] bool active() const { return active_; }

    /// The friction torque −b ω − c sat(ω/v₀) of one joint turning at ω.
    [[nodiscard]] double torque(double w) const {
        return -viscous_ * w - std::clamp(slope_ * w, -coulomb_, coulomb_);
    }

    /// The friction of both joints as a generalized force in the paper's absolute coordinates:
    /// joint torques φ₁ = φ(q̇₁), φ₂ = φ(q̇₂ − q̇₁) do the virtual work φ₁ δq₁ + φ₂ (δq₂ − δq₁),
    /// so Γ_f = (φ₁ − φ₂, φ₂) and Γ_f · q̇ = φ₁ q̇₁ + φ₂ (q̇₂ − q̇₁) ≤ 0. The same numbers as
    /// torque(), joint by joint.
    [[nodiscard]] Vec2 force(const Vec2& dq) const {
        const double p1 = torque(dq(0)), p2 = torque(dq(1) - dq(0));
        return {p1 - p2, p2};
    }

  private:
    double viscous_ = 0.0;  // b
    double coulomb_ = 0.0;  // c
    double slope_ = 0.0;    // c/v₀, the Coulomb term's slope below v₀
    bool active_ = false;
};

}  // namespace sa
