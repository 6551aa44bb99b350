#pragma once
/// @file SettingsMailbox.h
/// What the window asks of the simulation thread, waiting for its next control step.

#include <QtGlobal>
#include <atomic>
#include <functional>
#include <map>
#include <mutex>
#include <vector>

#include "run/RunSet.h"
#include "sim/Scenario.h"

namespace sa::ui {

/// The "latest settings" mailbox (STYLE: MuJoCo's pending_ struct): the window posts a
/// scenario per run, the latest posted for a run winning, and queues changes to the set
/// (add, remove, branch) in order; the worker takes everything at the start of its next
/// control step. The mutex guards only the contents and is never held while stepping;
/// full() is one atomic load, which the loop reads before every step.
class SettingsMailbox {
  public:
    /// A change to the set, run in the worker's thread between two steps.
    using SetChange = std::function<void(RunSet&)>;
    /// Everything posted since the last take().
    struct Contents {
        std::map<int, Scenario> settings;  ///< by run id; 0: the first run
        std::vector<SetChange> changes;    ///< in the order queued
        quint64 generation = 0;            ///< of the latest settings posted
    };

    /// Posts settings for run `run` (0: the first run); returns their generation (one
    /// count over all runs).
    quint64 post(int run, const Scenario& s);
    void queue(SetChange c);
    [[nodiscard]] bool full() const { return full_.load(std::memory_order_acquire); }
    /// Empties the mailbox.
    Contents take();

  private:
    mutable std::mutex mutex_;
    Contents contents_;
    std::atomic<bool> full_{false};
};

}  // namespace sa::ui
