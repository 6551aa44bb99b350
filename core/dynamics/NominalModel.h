#pragma once
/// @file NominalModel.h
/// The model a controller believes in: M0, C0 q̇, G0 of eq. (5)–(7).

#include <memory>
#include <string_view>

#include "dynamics/ArmModel.h"

namespace sa {

/// M̂, Ĉq̇ and Ĝ at one state, as a control law needs them in every step.
struct NominalTerms {
    Mat2 inertia;   ///< M̂(q)
    Vec2 coriolis;  ///< Ĉ(q, q̇) q̇
    Vec2 gravity;   ///< Ĝ(q)
};

/// The nominal dynamics used by a model-based control law. Implementations are
/// immutable after construction and cheap to evaluate (no allocation).
class NominalModel {
  public:
    virtual ~NominalModel() = default;
    /// All three terms at once, equal to the three functions below up to rounding. The
    /// default calls them; a model that shares work between them overrides it (the fuzzy
    /// model fires its rule base once instead of once per entry).
    [[nodiscard]] virtual NominalTerms evaluate(const Vec2& q, const Vec2& dq) const {
        return {inertia(q), coriolisTimesVelocity(q, dq), gravity(q)};
    }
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
    /// The three terms on one evaluation of the joints' sines.
    [[nodiscard]] NominalTerms evaluate(const Vec2& q, const Vec2& dq) const override {
        const JointTrig trig = JointTrig::of(q);
        return {model_.inertia(trig), model_.coriolis(trig, dq) * dq, model_.gravity(trig)};
    }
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
