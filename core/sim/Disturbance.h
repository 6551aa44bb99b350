#pragma once
/// @file Disturbance.h
/// The external disturbance Γ_ext(t) of section V.

#include <span>
#include <string_view>

#include "dynamics/Types.h"
#include "params/Param.h"

namespace sa {

/// Γ_ext(t) = A (0.2 sin(ωt) + 0.1 sin(2ωt)) on each joint; A = ω = 1 is the paper's.
struct DisturbanceParams {
    double amplitude = 1.0;  ///< A, scale of the paper's disturbance
    double frequency = 1.0;  ///< ω, rad/s

    static std::span<const Field<DisturbanceParams>> fields();
    static std::span<const ChoiceField<DisturbanceParams>> choices() { return {}; }
    void check(std::string_view) const {}

    bool operator==(const DisturbanceParams&) const = default;
};

/// Γ_ext(t), N·m, the same on both joints.
Vec2 disturbance(const DisturbanceParams& p, double t);

}  // namespace sa
