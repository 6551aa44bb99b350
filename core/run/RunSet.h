#pragma once
/// @file RunSet.h
/// Several runs side by side, stepped in lockstep: the window's comparison of laws and gains.

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sim/Simulation.h"
#include "sim/SnapshotLog.h"

namespace sa {

/// One run of a RunSet: a Simulation with the name the window shows for it.
struct Run {
    int id = 0;  ///< stable for the run's life, never reused within a set: colours follow it
    std::string name;
    std::unique_ptr<Simulation> sim;
    /// Snapshots every 0.1 s of the run's sim time, for branch(); bounded (SnapshotLog).
    SnapshotLog log;
    /// A held run does not catch up (a branch waiting for its settings); it still lags.
    bool held = false;
    /// The step of its parent this run branched from; -1 for a run from t = 0.
    long branchedAt = -1;
};

/// Up to kMaxRuns runs that share one clock. step() advances the clock by one control
/// period of the set and every run in the lockstep by the steps that bring it to the
/// clock's time (one, when the run's rate is the set's). A run added later starts at
/// t = 0 and lags: catchUp() steps it as fast as it is called until it reaches the
/// clock, and from then on it is in the lockstep. The runs are independent (each its
/// own plant, controller and metrics), so a run stepped in a set gives exactly what it
/// gives alone: the order of the steps between runs changes nothing.
class RunSet {
  public:
    static constexpr std::size_t kMaxRuns = 8;
    /// Receives each sample a run records, with the run's id.
    using SampleSink = std::function<void(int id, const Sample&)>;

    /// recordCap: each Simulation's own recorder (0 when the caller keeps the samples).
    explicit RunSet(std::size_t recordCap = Recorder::kDefaultCap) : recordCap_(recordCap) {}

    /// Adds a run of s at t = 0 and returns its id. Throws ValidationError for an invalid
    /// s and std::length_error when the set already has kMaxRuns runs.
    int add(const Scenario& s, std::string name);
    /// Adds a run that continues from sim (a branch: already at its start time) and
    /// returns its id; it lags, like an added run, when behind the clock.
    int adopt(std::unique_ptr<Simulation> sim, std::string name);
    /// A new run that starts from run `id`'s exact state after `step` steps (plant,
    /// controller and metrics, re-simulated from its nearest snapshot) and then takes
    /// `changed`; the original goes on as it was. Returns the new run's id; it lags, and
    /// catches up, from its start. Throws std::invalid_argument for no such run,
    /// std::out_of_range when the run's log cannot reach `step`, ValidationError for an
    /// invalid `changed` and std::length_error when the set is full.
    int branch(int id, long step, const Scenario& changed, std::string name);
    /// Holds a run (it does not catch up) or lets it go.
    void hold(int id, bool on);
    /// Removes the run and everything it holds; false when there is no such run.
    bool remove(int id);
    void clear();

    [[nodiscard]] Run* find(int id);
    [[nodiscard]] const Run* find(int id) const;
    [[nodiscard]] const std::vector<Run>& runs() const { return runs_; }
    [[nodiscard]] std::size_t size() const { return runs_.size(); }
    [[nodiscard]] bool full() const { return runs_.size() >= kMaxRuns; }

    /// The clock: control periods of the set since the last reset, and their time.
    [[nodiscard]] long steps() const { return steps_; }
    [[nodiscard]] double time() const { return static_cast<double>(steps_) * dt_; }
    /// The set's control period: the first run's.
    [[nodiscard]] double dt() const { return dt_; }

    /// True when the run still runs and is behind the clock.
    [[nodiscard]] bool lagging(const Run& r) const;
    [[nodiscard]] bool anyLagging() const;
    /// True when catchUp() has work: a lagging run that is not held.
    [[nodiscard]] bool catchingUp() const;
    /// Lets every held run go.
    void releaseHolds();
    /// True while some run in the lockstep can step (neither finished nor diverged).
    [[nodiscard]] bool running() const;

    /// One control period of the set: the clock advances and every run in the lockstep
    /// that still runs steps up to it. Does nothing (and returns false) when no run in
    /// the lockstep can step. Lagging runs wait for catchUp().
    bool step(const SampleSink& sink = {});
    /// Steps lagging runs towards the clock, at most maxSteps in all, the furthest
    /// behind first; returns the steps taken.
    long catchUp(long maxSteps, const SampleSink& sink = {});
    /// Every run back to t = 0 (Simulation::reset), and the clock too.
    void reset();

  private:
    // Steps r while it is behind time t; at most max steps. Returns the steps taken.
    long stepTo(Run& r, double t, long max, const SampleSink& sink);

    std::size_t recordCap_;
    std::vector<Run> runs_;
    int nextId_ = 1;
    long steps_ = 0;
    double dt_ = 1e-3;
};

}  // namespace sa
