#pragma once
/// @file SimulationWorker.h
/// A thin QObject adapter that steps sa::Simulation on its own thread.

#include <QObject>
#include <QString>
#include <QThread>
#include <QTimer>
#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <optional>

#include "SampleBatch.h"
#include "run/Pacer.h"
#include "sim/Simulation.h"

namespace sa::ui {

/// Owns the Simulation (plant and controller) and paces it against wall time (sa::Pacer).
/// The UI never touches the Simulation: it writes settings into a mailbox
/// (latest wins, applied at the start of the next control step), sets atomic
/// flags, and receives SampleBatch snapshots over queued signals at ≤ 60 Hz.
/// Paused, the worker sleeps: each request wakes it for one tick, so an idle
/// window costs no CPU. Live in the worker's thread after moveToThread(); see SimulationThread.
class SimulationWorker : public QObject {
    Q_OBJECT
  public:
    /// Speed value meaning "as fast as possible".
    static constexpr double kAsFastAsPossible = Pacer::kAsFastAsPossible;
    /// Shortest interval between two published batches (60 Hz).
    static constexpr double kPublishSeconds = 1.0 / 60.0;

    explicit SimulationWorker(const Scenario& s);
    ~SimulationWorker() override;

    // Thread-safe, called from the UI thread; none of them waits for a step.
    /// Posts new settings; the latest posted wins. Returns its generation number.
    quint64 submit(const Scenario& s);
    /// Runs or pauses; a finished or diverged run pauses again at once (its batch says why).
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

  public slots:
    /// Starts the pacing timer; call in the worker's thread (connect to QThread::started).
    void start();

  signals:
    void batchReady(sa::ui::SampleBatch batch);
    /// The run stopped on a non-finite or exploding state; the worker paused.
    void diverged(QString message);
    /// Posted settings were invalid for the loop and were not applied.
    void settingsRefused(QString message);

  private:
    void wake();
    void tick();
    void applyMailbox();
    bool canStep();
    void stepOnce();
    void publish(bool force);

    using Clock = SampleBatch::Clock;

    Simulation sim_;
    QTimer* timer_ = nullptr;

    // The mailbox: the mutex guards only these two members and is never held while stepping.
    mutable std::mutex mailboxMutex_;
    std::optional<Scenario> mailbox_;
    std::atomic<quint64> posted_{0};
    std::atomic<bool> mailboxFull_{false};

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
    Pacer pacer_;
    bool wasRunning_ = false;
    Clock::time_point lastPublish_;
    SampleBatch pending_;
};

/// Owns a SimulationWorker and the QThread it lives in; quit() + wait() on destruction.
/// The thread starts with start(), once the worker's signals are connected: its
/// first batch, the state at t = 0, then reaches them.
class SimulationThread {
  public:
    explicit SimulationThread(const Scenario& s);
    ~SimulationThread();
    SimulationThread(const SimulationThread&) = delete;
    SimulationThread& operator=(const SimulationThread&) = delete;

    void start();
    [[nodiscard]] SimulationWorker* worker() const { return worker_; }

  private:
    QThread thread_;
    SimulationWorker* worker_;
    bool started_ = false;
};

}  // namespace sa::ui
