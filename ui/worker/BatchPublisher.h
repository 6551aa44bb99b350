#pragma once
/// @file BatchPublisher.h
/// The samples the worker stepped since its last batch, and the batch made of them.

#include <QtGlobal>
#include <map>

#include "run/RunSet.h"
#include "worker/SampleBatch.h"

namespace sa::ui {

/// Gathers what the window has not seen yet (each run's new samples, which runs started
/// again, whether runs came or went) and makes the immutable SampleBatch the worker
/// sends by value (STYLE: Qt's mandelbrot example), at most one per kPublishSeconds
/// unless forced. Worker-thread state only.
class BatchPublisher {
  public:
    using Clock = SampleBatch::Clock;
    /// Shortest interval between two published batches (60 Hz).
    static constexpr double kPublishSeconds = 1.0 / 60.0;

    void collect(int id, const Sample& s) { pending_[id].samples.push_back(s); }
    /// The run (re)starts: the window begins its history again.
    void restart(int id) { pending_[id].reset = true; }
    /// The whole set restarted (a reset): every run's history begins again.
    void restartAll(const RunSet& runs);
    /// Runs came or went.
    void setChanged() { setChanged_ = true; }
    /// Drops what is pending for runs no longer in the set.
    void forgetRemoved(const RunSet& runs);

    /// Something the window has not seen: samples, a restart, a change of the set.
    [[nodiscard]] bool hasNews() const;
    /// A batch may go out at `now` (the last one is kPublishSeconds old).
    [[nodiscard]] bool due(Clock::time_point now) const;
    /// The batch of everything pending and of the set's state; empties what is pending.
    SampleBatch make(const RunSet& runs, quint64 generation, Clock::time_point appliedAt,
                     Clock::time_point now);

  private:
    std::map<int, RunBatch> pending_;  // by run id
    bool resetAll_ = false;
    bool setChanged_ = false;
    Clock::time_point last_ = Clock::now();
};

}  // namespace sa::ui
