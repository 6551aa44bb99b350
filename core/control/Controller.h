#pragma once
/// @file Controller.h
/// The one interface every control law implements.

#include <memory>
#include <string_view>

#include "control/ControlParams.h"
#include "dynamics/NominalModel.h"
#include "dynamics/Types.h"

namespace sa {

/// The desired trajectory at one instant.
struct ReferenceSample {
    Vec2 q = Vec2::Zero();
    Vec2 dq = Vec2::Zero();
    Vec2 ddq = Vec2::Zero();
};

/// What a controller computes in one control step.
struct ControlOutput {
    Vec2 torque = Vec2::Zero();      ///< Γ = Γe + Γs, N·m, absolute coordinates
    Vec2 equivalent = Vec2::Zero();  ///< Γe, the equivalent control (eq. 12)
    Vec2 switching = Vec2::Zero();   ///< Γs, the switching control (eq. 18)
    Vec2 sliding = Vec2::Zero();     ///< the sliding variable S per joint (eq. 9), or the law's own
};

/// State, reference and time in; torque out.
class Controller {
  public:
    virtual ~Controller() = default;
    [[nodiscard]] virtual ControlOutput compute(const ArmState& x, const ReferenceSample& r,
                                                double t) const = 0;
    /// Returns internal state (an integral, a filter) to its value at t = 0; called when a
    /// run resets. None of the shipped laws keeps any.
    virtual void reset() {}
    /// Takes new gains at once (live tweaking); the caller validated them.
    virtual void setParams(const ControlParams& p) = 0;
    [[nodiscard]] virtual ControllerKind kind() const = 0;
};

/// Builds the controller p.controller.kind on the given nominal model, through its
/// registry entry; throws std::invalid_argument when there is no model or no such law.
std::unique_ptr<Controller> makeController(const ControlParams& p,
                                           std::shared_ptr<const NominalModel> model);

}  // namespace sa
