#pragma once
/// @file Controller.h
/// The one interface every control law implements.

#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "control/ControlParams.h"
#include "control/ControllerRegistry.h"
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

/// State, reference and time in; torque out. A law with internal state (the integral of
/// sta, the adaptive parameters of fsmc) keeps compute() a pure function of that state and
/// changes it only in advance(), which the loop calls once per control step; reset() puts
/// it back, setParams() keeps it, and saveState()/loadState() carry it into a snapshot and
/// out of it bit for bit (docs/model.md §8).
class Controller {
  public:
    virtual ~Controller() = default;
    [[nodiscard]] virtual ControlOutput compute(const ArmState& x, const ReferenceSample& r,
                                                double t) const = 0;
    /// Moves the internal state over one control period dt, after compute() at the same
    /// (x, r); `applied` is the torque that was held on the plant (after any limit).
    /// Stateless laws do nothing.
    virtual void advance(const ArmState& /*x*/, const ReferenceSample& /*r*/,
                         const Vec2& /*applied*/, double /*dt*/) {}
    /// Returns internal state to its value at t = 0; called when a run resets.
    virtual void reset() {}
    /// Per joint, the Euclidean norm of the internal state (|v| of sta, ‖θ‖ of fsmc);
    /// zero for a stateless law.
    [[nodiscard]] virtual Vec2 stateNorm() const { return Vec2::Zero(); }
    /// The internal state as plain numbers, in an order only the law knows; empty for a
    /// stateless law. What a snapshot keeps of the controller.
    [[nodiscard]] virtual std::vector<double> saveState() const { return {}; }
    /// Puts back exactly the state saveState() gave (of a law of the same kind); throws
    /// std::invalid_argument when the count of numbers does not fit.
    virtual void loadState(std::span<const double> state) { expectStateSize(state, 0); }
    /// Takes new gains at once (live tweaking); the caller validated them. Keeps the
    /// internal state.
    virtual void setParams(const ControlParams& p) = 0;
    /// Takes a new nominal model (the arm or the fuzzy model changed) and keeps the
    /// internal state; a model-free law ignores it.
    virtual void setModel(std::shared_ptr<const NominalModel> /*model*/) {}
    [[nodiscard]] virtual ControllerKind kind() const = 0;

  protected:
    /// Throws std::invalid_argument unless state holds n numbers.
    void expectStateSize(std::span<const double> state, std::size_t n) const;
};

/// Builds the controller p.controller.kind on the given nominal model, through its
/// registry entry; throws std::invalid_argument when there is no such law, or no model for a
/// law that reads one (every law but the model-free fsmc).
std::unique_ptr<Controller> makeController(const ControlParams& p,
                                           std::shared_ptr<const NominalModel> model);

}  // namespace sa
