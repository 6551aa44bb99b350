#pragma once
/// @file SimulationWorker.h
/// The simulation thread's worker: it steps the runs, paced against wall time, and runs
/// the window's commands in the order the window gave them.

#include <QObject>
#include <QString>
#include <QTimer>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "run/Pacer.h"
#include "run/RunSet.h"
#include "worker/BatchPublisher.h"
#include "worker/CatchUpWatch.h"
#include "worker/SampleBatch.h"
#include "worker/WorkerCommands.h"

namespace sa::ui {

/// Owns the runs (a sa::RunSet of Simulations: plant and controller) and steps them in
/// lockstep against wall time × speed (sa::Pacer). The window never touches a
/// Simulation: each call below pushes one command onto one ordered queue
/// (WorkerCommands: settings, Run, Pause, Step, Reset, speed, stop time, add, remove,
/// branch, replace), and the worker takes the queue at each step boundary and runs its
/// commands in that order. What it stepped goes back as SampleBatch values over a queued
/// signal, at ≤ 60 Hz (BatchPublisher). A run added late catches up as fast as the
/// machine allows, running or paused, then joins the lockstep (CatchUpWatch times it).
/// Paused with nothing to catch up, the worker sleeps: a command wakes it, so an idle
/// window costs no CPU. Lives in its thread after moveToThread(); see SimulationThread.
class SimulationWorker : public QObject {
    Q_OBJECT
  public:
    /// Speed value meaning "as fast as possible".
    static constexpr double kAsFastAsPossible = Pacer::kAsFastAsPossible;
    /// Shortest interval between two published batches (60 Hz).
    static constexpr double kPublishSeconds = BatchPublisher::kPublishSeconds;

    /// One run of s, named name.
    explicit SimulationWorker(const Scenario& s, const std::string& name = {});
    ~SimulationWorker() override;

    // Thread-safe, called from the window's thread: each queues a command and returns at
    // once. The worker runs them in this order at its next step boundary.
    /// New settings for the run `run` (from its next control step); the latest posted for
    /// a run wins. Returns their generation (one count over all runs), which the batches
    /// that follow report.
    quint64 submit(int run, const Scenario& s);
    /// The same for the set's first run (a window with one run, or a set just replaced).
    quint64 submit(const Scenario& s);
    /// Adds a run of s at t = 0 (it catches up); refused with settingsRefused when the
    /// set is full or s is invalid.
    void addRun(const Scenario& s, const std::string& name);
    void removeRun(int id);
    /// A new run from run `id`'s exact state after `step` steps, with the settings
    /// `changed` (RunSet::branch); paused, it waits there until the set runs.
    void branchRun(int id, long step, const Scenario& changed, const std::string& name);
    /// Replaces every run by runs of these scenarios, at t = 0.
    void replaceRuns(const std::vector<std::pair<Scenario, std::string>>& runs);
    /// Runs or pauses; a finished or diverged set pauses again at once (its batch says why).
    void setRunning(bool on);
    /// Whether the set runs, or will once the worker has taken what was asked.
    [[nodiscard]] bool running() const { return commands_.running(); }
    /// Sim time per wall time, 0.1 … 10, or kAsFastAsPossible.
    void setSpeed(double factor);
    /// Advances exactly one control period while paused.
    void requestStep();
    /// Back to t = 0, applying the settings that need a reset.
    void requestReset();
    /// Pauses by itself once sim time reaches t (scripted runs); t < 0 for never.
    void setStopTime(double t);
    /// Whether runs at time t have reached the stop time `stop`, their period being dt:
    /// the step nearest it. The one rule of the pause and of whoever waits for it.
    [[nodiscard]] static constexpr bool reachedStop(double t, double stop, double dt) {
        return stop >= 0.0 && t >= stop - 0.5 * dt;
    }

  public slots:
    /// Starts the pacing timer; call in the worker's thread (connect to QThread::started).
    void start();

  private slots:
    // What is due: the commands, then the steps; the pacing timer's and each wake's.
    void tick();

  signals:
    void batchReady(sa::ui::SampleBatch batch);
    /// A run stopped on a non-finite or exploding state (it steps no more; the others
    /// go on, and the worker pauses when none is left).
    void diverged(QString message);
    /// Posted settings or a change to the set were refused and not applied.
    void settingsRefused(QString message);
    /// A run that lagged (added or branched late) joined the lockstep: the wall time it
    /// took from the worker's first look at it, and the worker thread's CPU time, ms.
    void caughtUp(int id, double wallMs, double cpuMs);

  private:
    using Clock = SampleBatch::Clock;

    void push(WorkerCommand c);
    void wake();
    // Runs the queued commands in order; true when the window must hear of it at once
    // (a reset, a change to the set).
    bool drain();
    bool run(const command::SetRunning& c);
    bool run(const command::Step& c);
    bool run(const command::Reset& c);
    bool run(const command::SetSpeed& c);
    bool run(const command::SetStopTime& c);
    bool run(const command::ApplySettings& c);
    bool run(const command::AddRun& c);
    bool run(const command::RemoveRun& c);
    bool run(const command::BranchRun& c);
    bool run(const command::ReplaceRuns& c);
    template <class Change>
    bool changeSet(Change change);
    // Pauses by itself: the stop time, the runs' end, a divergence.
    void stop();
    // Paused: a late run catching up, and a batch of what changed.
    void tickPaused(bool changed);
    // Running: the steps wall time says are due, then the late runs.
    void tickRunning(bool changed);
    void stepOnce();
    // Steps the late runs until `until` or until the window asks something.
    void catchUp(Clock::time_point until);
    void publish(bool force);
    void checkDivergence();
    void reportCaughtUp();

    RunSet runs_;
    QTimer* timer_ = nullptr;
    WorkerCommands commands_;

    // Worker-thread state only: what the commands set, and what the batches said.
    bool running_ = false;
    double speed_ = 1.0;
    double stopAt_ = -1.0;
    quint64 generation_ = 0;    // of the settings applied
    quint64 publishedGen_ = 0;  // reported by the last batch
    Clock::time_point appliedAt_;
    bool stampStep_ = false;  // the next step is the first under generation_
    Pacer pacer_;
    BatchPublisher batches_;
    CatchUpWatch catchUps_;
    std::map<int, RunStatus> reported_;  // each run's status as last checked
};

}  // namespace sa::ui
