#pragma once
/// @file NominalModel.h
/// The model a controller believes in: M0, C0 q̇, G0 of eq. (5)–(7).

#include <memory>
#include <string_view>

#include "dynamics/ArmModel.h"

namespace sa {

/// The nominal dynamics used by a model-based control law. Implementations are
/// immutable after construction and cheap to evaluate (no allocation).
class NominalModel {
public:
    virtual ~NominalModel() = default;
    /// M̂(q)
    [[nodiscard]] virtual Mat2 inertia(const Vec2& q) const = 0;
    /// Ĉ(q, q̇) q̇
    [[nodiscard]] virtual Vec2 coriolisTimesVelocity(const Vec2& q, const Vec2& dq) const = 0;
    /// Ĝ(q)
    [[nodiscard]] virtual Vec2 gravity(const Vec2& q) const = 0;
    [[nodiscard]] virtual std::string_view name() const = 0;
};

/// The exact analytic model with the nominal parameters (the correct Coriolis form).
class ExactNominalModel final : public NominalModel {
public:
    explicit ExactNominalModel(const ArmParams& nominal) : model_(nominal) {}
    [[nodiscard]] Mat2 inertia(const Vec2& q) const override { return model_.inertia(q); }
    [[nodiscard]] Vec2 coriolisTimesVelocity(const Vec2& q, const Vec2& dq) const override {
        return model_.coriolis(q, dq) * dq;
    }
    [[nodiscard]] Vec2 gravity(const Vec2& q) const override { return model_.gravity(q); }
    [[nodiscard]] std::string_view name() const override { return "exact"; }

private:
    ArmModel model_;
};

}  // namespace sa
