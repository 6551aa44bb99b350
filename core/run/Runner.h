#pragma once
/// @file Runner.h
/// One scenario run to its end, without a window; shared by `run` and `compare`.

#include <array>
#include <functional>
#include <optional>
#include <string>

#include "control/FiniteTimeBound.h"
#include "run/RunLimits.h"
#include "run/StopToken.h"
#include "sim/Metrics.h"
#include "sim/Simulation.h"

namespace sa {

/// Everything a run reports.
struct RunResult {
    Scenario scenario;
    /// Running when interrupted (interruptedBy != 0) or stopped at a limit (overLimit): the
    /// metrics then cover [0, time) only.
    RunStatus status = RunStatus::Running;
    /// divergence: time and state; interruption: the reason and time; a limit: which and when
    std::string message;
    /// Why the run stopped before its end (the stop token's reason: the signal, SIGINT or
    /// SIGTERM, or StopToken::kCancelled), or 0.
    int interruptedBy = 0;
    /// Set when the run stopped because its efforts so far broke one of its RunLimits.
    std::optional<LimitBreak> overLimit;
    long steps = 0;       ///< control steps taken (= rows written)
    long totalSteps = 0;  ///< control steps in the scenario's duration
    double time = 0.0;    ///< s, simulated time reached
    std::array<JointMetrics, 2> joints{};
    /// Why maxErrorAfter or settlingTime is missing, when it is ("" otherwise).
    std::string lateNote, settleNote;
    /// What ran when loop.duration is not a whole number of control periods ("" when
    /// it is): see LoopParams::roundingNote.
    std::string durationNote;
    /// The NFTSMC reaching-time bound (eqs. 21–23) from the initial error, per joint.
    std::array<FiniteTimeBound, 2> bounds{};
};

/// Runs s (already validated) to its duration or its divergence, handing every
/// recorded sample to onSample when given. Deterministic: no clocks, no shared state.
/// Stops early, with interruptedBy set, once `stop` is requested, and with overLimit set
/// after the first step whose efforts so far prove one of `limits` broken (a step that
/// diverges reports the divergence).
RunResult simulate(const Scenario& s, const std::function<void(const Sample&)>& onSample = {},
                   const StopToken& stop = StopToken::none(),
                   const RunLimits& limits = RunLimits::none());

}  // namespace sa
