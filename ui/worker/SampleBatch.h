#pragma once
/// @file SampleBatch.h
/// What the simulation worker publishes to the window: an immutable snapshot, by value.

#include <QMetaType>
#include <array>
#include <chrono>
#include <string>
#include <vector>

#include "sim/Metrics.h"
#include "sim/Sample.h"
#include "sim/Scenario.h"
#include "sim/Simulation.h"

namespace sa::ui {

/// One run's samples stepped since the last batch, with the state they leave behind.
struct RunBatch {
    int id = 0;                   ///< the run's id in the worker's RunSet
    std::string name;             ///< what differs from the loaded scenario, e.g. "smc"
    std::vector<Sample> samples;  ///< in time order; may be empty (e.g. after a reset)
    /// The run (re)started before these samples: at a reset, or new in the set; the
    /// window's history of it starts again.
    bool reset = false;
    double time = 0.0;  ///< the run's sim time after the last sample, s
    /// The run's latest sample: the last of `samples`, or before the first step
    /// (at start and after a reset) the initial state at t = 0, without torques.
    Sample current;
    long steps = 0;                         ///< control steps since the last reset
    double dt = 1e-3;                       ///< control period the run steps at now, s
    std::array<JointMetrics, 2> metrics{};  ///< since the last reset
    /// Finished (at loop.duration) or diverged: the run steps no more until a reset.
    RunStatus status = RunStatus::Running;
    /// Behind the others (added or branched late), catching up.
    bool lagging = false;
    /// A branch waiting, where it branched, for the set to run (its settings may change).
    bool held = false;
    /// Its snapshot log reached its cap: a branch from after the last change of its
    /// settings is no longer exact (SnapshotLog::full()).
    bool snapshotsFull = false;
    /// The time the run branched from its parent at, s; < 0 for a run from t = 0.
    double branchedAt = -1.0;
    /// The latest settings the run took: those it runs now, and those that wait for
    /// the next reset (the plant, the initial state and every field its table marks
    /// needsReset, loop.rate among them), as Simulation::scenario() reports them.
    Scenario applied;
};

/// The whole set of runs after a batch of steps.
struct SampleBatch {
    using Clock = std::chrono::steady_clock;

    /// Every run of the set, in its order; a run the batch does not list was removed.
    std::vector<RunBatch> runs;
    bool reset = false;  ///< the whole set restarted before these samples
    double time = 0.0;   ///< the lockstep's sim time, s
    long steps = 0;      ///< the lockstep's control steps since the last reset
    double dt = 1e-3;    ///< the lockstep's control period, s
    /// Running while some run in the lockstep can step; otherwise finished, or
    /// diverged when every run that stopped did so by diverging.
    RunStatus status = RunStatus::Running;
    quint64 generation = 0;  ///< of the last settings applied
    /// Wall time at which that generation reached the torque: the end of the first control
    /// step under it (paused, until a step: the time it was applied).
    Clock::time_point appliedAt;

    /// The run with this id, or nullptr.
    [[nodiscard]] const RunBatch* find(int id) const {
        for (const RunBatch& r : runs)
            if (r.id == id) return &r;
        return nullptr;
    }
};

}  // namespace sa::ui

Q_DECLARE_METATYPE(sa::ui::SampleBatch)
