#pragma once
/// @file WorkerCommands.h
/// What the window asks of the simulation worker: commands, queued in the order asked.

#include <QtGlobal>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "sim/Scenario.h"

namespace sa::ui {

/// The worker's protocol: each thing the window can ask, as a value.
namespace command {
/// Run (on) or pause.
struct SetRunning {
    bool on = false;
};
/// One control period, while paused (running, there is nothing to step by hand).
struct Step {};
/// Every run back to t = 0; the settings that wait for a reset take effect.
struct Reset {};
/// Sim time per wall time (Pacer's speed, or Pacer::kAsFastAsPossible).
struct SetSpeed {
    double factor = 1.0;
};
/// Pause by itself once sim time reaches t; t < 0 for never.
struct SetStopTime {
    double t = -1.0;
};
/// New settings, the latest posted for a run winning (they take effect from the next
/// control step).
struct ApplySettings {
    struct ForRun {
        std::optional<int> run;  ///< the run's id; none: the set's first run
        Scenario settings;
    };
    std::vector<ForRun> runs;  ///< one per run, in the order last posted
    quint64 generation = 0;    ///< of the latest posted
};
struct AddRun {
    Scenario scenario;
    std::string name;
};
struct RemoveRun {
    int id = 0;
};
/// A new run from run `id`'s exact state after `step` steps, with the settings `changed`.
struct BranchRun {
    int id = 0;
    long step = 0;
    Scenario changed;
    std::string name;
};
/// Every run replaced by runs of these scenarios at t = 0, all or nothing.
struct ReplaceRuns {
    std::vector<std::pair<Scenario, std::string>> runs;
};
}  // namespace command

using WorkerCommand =
    std::variant<command::SetRunning, command::Step, command::Reset, command::SetSpeed,
                 command::SetStopTime, command::ApplySettings, command::AddRun, command::RemoveRun,
                 command::BranchRun, command::ReplaceRuns>;

/// The one ordered queue between the window's thread and the worker's: the window pushes
/// commands, the worker takes them all at a step boundary and runs them in the order
/// pushed, so a Reset asked before a Run or a Step comes before it by construction.
/// Settings posted one after the other merge into one command (latest wins per run, one
/// pending scenario per run however many are posted); anything else between two posts
/// keeps them apart. The mutex guards the queue only and is never held while stepping.
class WorkerCommands {
  public:
    /// Queues c. True when the worker must be woken: no wake is on its way yet (one wake,
    /// however many commands follow before it comes).
    bool push(WorkerCommand c);

    struct Posted {
        quint64 generation = 0;  ///< one count over every post, from 1
        bool wake = false;       ///< as push() returns
    };
    /// Posts settings for run `run` (none: the set's first run when the worker gets them).
    Posted post(std::optional<int> run, const Scenario& s);

    /// The worker's tick has come: a command pushed from now on wakes it again.
    void woken();
    /// Everything queued, in order; the queue is then empty.
    std::vector<WorkerCommand> take();
    [[nodiscard]] bool pending() const;

    /// Whether the worker runs once it has taken what is queued: as the last SetRunning
    /// pushed says, unless the worker stopped by itself since it took that one.
    [[nodiscard]] bool running() const;
    /// The worker paused by itself (the stop time, the runs' end, a divergence). A
    /// SetRunning still queued stays the last word.
    void stopped();

  private:
    mutable std::mutex mutex_;
    std::vector<WorkerCommand> queue_;
    quint64 generation_ = 0;
    bool running_ = false;
    bool wakeOnItsWay_ = false;
};

}  // namespace sa::ui
