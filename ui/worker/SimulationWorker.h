#pragma once
/// @file SimulationWorker.h
/// A thin QObject adapter that steps a sa::RunSet on its own thread.

#include <QObject>
#include <QString>
#include <QTimer>
#include <atomic>
#include <chrono>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "run/Pacer.h"
#include "run/RunSet.h"
#include "worker/BatchPublisher.h"
#include "worker/CatchUpWatch.h"
#include "worker/SampleBatch.h"
#include "worker/SettingsMailbox.h"

namespace sa::ui {

/// Owns the runs (each a Simulation: plant and controller) and paces their lockstep
/// against wall time (sa::Pacer). The UI never touches a Simulation: it writes settings
/// into a mailbox (latest wins per run, applied at the start of the next control step),
/// queues changes to the set (add, remove), sets atomic flags, and receives SampleBatch
/// snapshots over queued signals at ≤ 60 Hz. A run added late catches up as fast as the
/// machine allows, running or paused, then joins the lockstep. Paused with nothing to
/// catch up, the worker sleeps: each request wakes it for one tick, so an idle window
/// costs no CPU. Lives in the worker's thread after moveToThread(); see SimulationThread.
/// Its parts: the mailbox (SettingsMailbox), the batches (BatchPublisher), the pace
/// (sa::Pacer); this class drives the set with them, tick by tick.
class SimulationWorker : public QObject {
    Q_OBJECT
  public:
    /// Speed value meaning "as fast as possible".
    static constexpr double kAsFastAsPossible = Pacer::kAsFastAsPossible;
    /// Shortest interval between two published batches (60 Hz).
    static constexpr double kPublishSeconds = BatchPublisher::kPublishSeconds;
    /// A change to the set, run in the worker's thread between two steps.
    using SetChange = SettingsMailbox::SetChange;

    /// One run of s, named name.
    explicit SimulationWorker(const Scenario& s, const std::string& name = {});
    ~SimulationWorker() override;

    // Thread-safe, called from the UI thread; none of them waits for a step.
    /// Posts new settings for the run `run`; the latest posted for a run wins. Returns
    /// its generation number (one count over all runs).
    quint64 submit(int run, const Scenario& s);
    /// The same for the first run of the set (a window with one run).
    quint64 submit(const Scenario& s);
    /// Queues a change to the set (add, remove, branch); changes run in their order.
    void change(SetChange c);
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
    [[nodiscard]] bool running() const { return running_.load(); }
    /// Sim time per wall time, 0.1 … 10, or kAsFastAsPossible.
    void setSpeed(double factor);
    [[nodiscard]] double speed() const { return speed_.load(); }
    /// Advances exactly one control period while paused.
    void requestStep();
    /// Back to t = 0, applying the settings that need a reset.
    void requestReset();
    /// Pauses by itself once sim time reaches t (scripted runs); t < 0 for never.
    void setStopTime(double t) { stopAt_.store(t); }
    /// Whether runs at time t have reached the stop time `stop`, their period being dt:
    /// the step nearest it. The one rule of the pause and of whoever waits for it.
    [[nodiscard]] static constexpr bool reachedStop(double t, double stop, double dt) {
        return stop >= 0.0 && t >= stop - 0.5 * dt;
    }

  public slots:
    /// Starts the pacing timer; call in the worker's thread (connect to QThread::started).
    void start();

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

    void wake();
    void tick();
    // The paused worker: requested steps, a late run catching up, what changed.
    bool resetIfAsked();  // true if it reset
    void tickPaused(bool changed);
    // The running worker: the steps wall time says are due, then the late runs.
    void tickRunning(bool changed);
    void applyMailbox();
    bool canStep();
    void stepOnce();
    // Steps the late runs until `until` or until the window asks something.
    void catchUp(Clock::time_point until);
    [[nodiscard]] bool asked() const;
    void publish(bool force);
    void checkDivergence();
    void reportCaughtUp();

    RunSet runs_;
    QTimer* timer_ = nullptr;
    SettingsMailbox mailbox_;

    std::atomic<bool> running_{false};
    std::atomic<double> speed_{1.0};
    std::atomic<double> stopAt_{-1.0};
    std::atomic<int> stepsRequested_{0};
    std::atomic<bool> resetRequested_{false};
    std::atomic<bool> wakePosted_{false};

    // Worker-thread state only.
    quint64 generation_ = 0;    // applied to the loop
    quint64 publishedGen_ = 0;  // reported by the last batch
    Clock::time_point appliedAt_;
    bool stampStep_ = false;  // the next step is the first under generation_
    Pacer pacer_;
    bool wasRunning_ = false;
    bool setChanged_ = false;  // runs added or removed since the last batch
    BatchPublisher batches_;
    CatchUpWatch catchUps_;
    std::map<int, RunStatus> reported_;  // each run's status as last checked
};

}  // namespace sa::ui
