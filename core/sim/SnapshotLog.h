#pragma once
/// @file SnapshotLog.h
/// Snapshots of one run at a fixed interval of sim time, bounded in memory, and seek(): the
/// exact state at any step, re-simulated from the nearest earlier snapshot (docs/model.md §9).

#include <cstddef>
#include <limits>
#include <vector>

#include "sim/Snapshot.h"

namespace sa {

class Simulation;

/// The snapshots of one run, in step order. offer() the run once before its first step and
/// after every step: it keeps a snapshot on the grid of `interval` of sim time and one
/// wherever the active settings changed (a snapshot's settings are those of the steps after
/// it, so a re-simulation from the nearest earlier snapshot runs the very settings the run
/// ran). When the next snapshot would pass the cap, the grid is thinned: every other grid
/// snapshot goes and the interval doubles, so the whole run stays reachable at a longer
/// re-simulation. Only when nothing is left to thin (every snapshot marks a change of the
/// settings) is the log full(): it takes no more snapshots, and seek() refuses a step past
/// a change it could not keep (exactUntil()).
class SnapshotLog {
  public:
    static constexpr double kDefaultInterval = 0.1;  ///< s of sim time
    /// 16 MiB per run. A snapshot is about 1.1 KB (1.9 KB for fsmc, whose adaptive
    /// parameters are 102 numbers): 10 simulated minutes at 0.1 s, the Recorder's default
    /// cap at 1 kHz, are about 6,000 snapshots, 7–12 MB.
    static constexpr std::size_t kDefaultCapBytes = std::size_t{16} << 20;

    /// Throws std::invalid_argument unless interval > 0 s.
    explicit SnapshotLog(double interval = kDefaultInterval,
                         std::size_t capBytes = kDefaultCapBytes);

    /// Looks at the run after a step (or before the first): takes a snapshot when its step
    /// is on the grid, when its active settings differ from the last snapshot's, or when the
    /// log is empty; replaces the last snapshot when it is of the same step with other
    /// settings (a branch: restore, then setScenario). A run that went back (restore to an
    /// earlier step) first drops what the log held after that step.
    void offer(const Simulation& sim);
    /// The latest snapshot at or before `step`, or nullptr.
    [[nodiscard]] const Snapshot* atOrBefore(long step) const;
    /// Forgets the snapshots after `step` (the run goes on differently from there).
    void dropAfter(long step);
    /// Forgets every snapshot and the thinning (the run was reset).
    void clear();

    /// Bytes held by the snapshots (Snapshot::bytes() summed); never above cap().
    [[nodiscard]] std::size_t bytes() const { return bytes_; }
    [[nodiscard]] std::size_t cap() const { return cap_; }
    [[nodiscard]] std::size_t size() const { return log_.size(); }
    [[nodiscard]] const std::vector<Snapshot>& snapshots() const { return log_; }
    /// The grid in control steps (0 before the first offer): interval × rate, doubled by
    /// each thinning.
    [[nodiscard]] long stride() const { return stride_; }
    /// How many times the grid was thinned.
    [[nodiscard]] int thinnings() const { return thinnings_; }
    /// True when the cap stopped the log (nothing left to thin).
    [[nodiscard]] bool full() const { return full_; }
    /// The last step seek() reaches exactly: the settings changed while the log was full,
    /// and the log cannot tell whether the step at which it saw the change already ran the
    /// new settings, so it stops one step before.
    [[nodiscard]] long exactUntil() const { return exactUntil_; }

  private:
    void add(const Simulation& sim, bool changed);
    bool thin();

    double interval_;
    std::size_t cap_;
    std::vector<Snapshot> log_;
    std::size_t bytes_ = 0;
    long stride_ = 0;
    int thinnings_ = 0;
    bool full_ = false;
    long exactUntil_ = std::numeric_limits<long>::max();
};

/// The exact state of the logged run after `step` steps: the nearest snapshot at or before
/// it, restored into a scratch Simulation and stepped on to `step`. Its `last` is the sample
/// the run recorded at that step. Throws std::out_of_range when the log cannot reach `step`
/// (no snapshot before it, past exactUntil(), or past the step where the run diverged).
[[nodiscard]] Snapshot seek(const SnapshotLog& log, long step);

}  // namespace sa
