#pragma once
/// @file SampleBatch.h
/// What the simulation worker publishes to the window: an immutable snapshot, by value.

#include <QMetaType>
#include <array>
#include <chrono>
#include <vector>

#include "sim/Metrics.h"
#include "sim/Sample.h"
#include "sim/Scenario.h"
#include "sim/Simulation.h"

namespace sa::ui {

/// The samples stepped since the last batch, with the state they leave behind.
struct SampleBatch {
    using Clock = std::chrono::steady_clock;

    std::vector<Sample> samples;  ///< in time order; may be empty (e.g. after a reset)
    bool reset = false;           ///< the run restarted before these samples
    double time = 0.0;            ///< sim time after the last sample, s
    /// The loop's latest sample: the last of `samples`, or before the first step
    /// (at start and after a reset) the initial state at t = 0, without torques.
    Sample current;
    long steps = 0;                         ///< control steps since the last reset
    double dt = 1e-3;                       ///< control period the loop runs now, s
    std::array<JointMetrics, 2> metrics{};  ///< since the last reset
    /// Finished (at loop.duration) or diverged: Run and Step do nothing until a reset.
    RunStatus status = RunStatus::Running;
    /// The latest settings the loop took: those it runs now, and those that wait for
    /// the next reset (the plant, the initial state and every field its table marks
    /// needsReset, loop.rate among them), as Simulation::scenario() reports them.
    Scenario applied;
    quint64 generation = 0;       ///< the last mailbox generation applied
    Clock::time_point appliedAt;  ///< wall time at which that generation was applied
};

}  // namespace sa::ui

Q_DECLARE_METATYPE(sa::ui::SampleBatch)
