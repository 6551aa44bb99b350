#pragma once
/// @file RunLimits.h
/// Bounds on a run's figures of effort that let it stop as soon as one is proven broken.
/// The three efforts of the applied torque only grow during a run (max |τ|, ∫τ² dt, and
/// the total variation of τ divided by the run's whole duration), so once the value so far
/// is above a limit the whole run's value is too: the rest of the run cannot bring it back.

#include <array>
#include <optional>
#include <string_view>

#include "sim/Metrics.h"

namespace sa {

/// Limits on every joint's efforts; a run stops at the first step that proves one broken.
/// None set (the default): the run goes to its end.
struct RunLimits {
    std::optional<double> chattering;    ///< N·m/s: total variation of τ per second of the run
    std::optional<double> maxTorque;     ///< N·m: max |τ|
    std::optional<double> torqueEnergy;  ///< N²m²s: ∫τ² dt
    [[nodiscard]] bool any() const { return chattering || maxTorque || torqueEnergy; }
    /// No limit at all.
    [[nodiscard]] static const RunLimits& none() noexcept;
};

/// What one joint's efforts over the whole run are at least, known from its first steps.
struct EffortBounds {
    double chattering = 0.0;    ///< N·m/s: the total variation so far / the run's whole duration
    double maxTorque = 0.0;     ///< N·m: max |τ| so far
    double torqueEnergy = 0.0;  ///< N²m²s: ∫τ² dt so far
};

/// Where and why a run stopped at a limit.
struct LimitBreak {
    /// The effort that broke, by the metric table's name: "chattering", "maxTorque" or
    /// "torqueEnergy" (the first of them, in that order, when several broke at one step).
    std::string_view metric;
    int joint = 0;            ///< 0 or 1 (the first joint when both broke)
    double time = 0.0;        ///< s, the simulated time reached (the step it broke at included)
    double limit = 0.0;       ///< the limit broken
    double lowerBound = 0.0;  ///< the whole run's value is at least this, which is above the limit
    std::array<EffortBounds, 2> bounds{};  ///< every effort's lower bound per joint, at that time
};

/// Watches one run's metrics against limits, step after step.
class LimitWatch {
  public:
    /// For a run of totalSteps control periods of dt from t = 0.
    LimitWatch(const RunLimits& limits, long totalSteps, double dt);
    /// The lower bounds of the whole run's efforts from the metrics so far.
    [[nodiscard]] std::array<EffortBounds, 2> bounds(const Metrics& m) const;
    /// The first limit the metrics so far prove broken at `time`, or nullopt.
    [[nodiscard]] std::optional<LimitBreak> check(const Metrics& m, double time) const;

  private:
    RunLimits limits_;
    double duration_ = 0.0;  ///< the whole run's duration as the metrics sum it
};

}  // namespace sa
