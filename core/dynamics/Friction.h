#pragma once
/// @file Friction.h
/// Viscous and Coulomb friction in the arm's two revolute joints, the same on every plant
/// (docs/model.md §10).

#include <cmath>
#include <span>
#include <string_view>

#include "math/Vec.h"
#include "params/Param.h"

namespace sa {

/// Friction at each joint against its own rate (the shoulder's q̇₁, the elbow's q̇₂ − q̇₁).
/// The defaults are the paper's frictionless arm.
struct FrictionParams {
    double viscous = 0.0;     ///< N·m·s/rad, b of τ_f = −b ω
    double coulomb = 0.0;     ///< N·m, c of τ_f = −c ω/√(ω² + v₀²)
    double smoothing = 0.01;  ///< rad/s, v₀: below it the Coulomb term acts as a damper c/v₀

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

/// The friction torque −b ω − c ω/√(ω² + v₀²) of one joint turning at ω.
inline double jointFriction(const FrictionParams& f, double w) {
    double t = -f.viscous * w;
    if (f.coulomb != 0.0) t -= f.coulomb * w / std::sqrt(w * w + f.smoothing * f.smoothing);
    return t;
}

/// The friction of both joints as a generalized force in the paper's absolute coordinates:
/// joint torques φ₁ = f(q̇₁), φ₂ = f(q̇₂ − q̇₁) do the virtual work φ₁ δq₁ + φ₂ (δq₂ − δq₁), so
/// Γ_f = (φ₁ − φ₂, φ₂) and Γ_f · q̇ = φ₁ q̇₁ + φ₂ (q̇₂ − q̇₁) ≤ 0. Both joints in one pair of
/// vector operations (one square root and one division for the two): RK4 takes it at every
/// stage. The same numbers as jointFriction, joint by joint.
inline Vec2 frictionForce(const FrictionParams& f, const Vec2& dq) {
    const Eigen::Array2d w(dq(0), dq(1) - dq(0));
    Eigen::Array2d p = -f.viscous * w;
    if (f.coulomb != 0.0) p -= f.coulomb * w / (w * w + f.smoothing * f.smoothing).sqrt();
    return {p(0) - p(1), p(1)};
}

}  // namespace sa
