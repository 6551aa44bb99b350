#include "sim/SnapshotLog.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/Simulation.h"

namespace sa {

SnapshotLog::SnapshotLog(double interval, std::size_t capBytes)
    : interval_(interval), cap_(capBytes) {
    if (!(interval > 0.0))
        throw std::invalid_argument("snapshot interval = " + std::to_string(interval) +
                                    " s: must be > 0");
}

void SnapshotLog::offer(const Simulation& sim) {
    const long n = sim.stepCount();
    if (!log_.empty() && n < log_.back().step) dropAfter(n);
    if (log_.empty()) {
        stride_ = std::max(1L, std::lround(interval_ / sim.dt()));
        add(sim, true);
        return;
    }
    Snapshot& last = log_.back();
    const bool changed = sim.activeScenario() != last.scenario;
    if (n == last.step) {
        if (changed) {
            bytes_ -= last.bytes();
            last = sim.snapshot();
            bytes_ += last.bytes();
        }
        return;
    }
    if (changed || n % stride_ == 0) add(sim, changed);
}

void SnapshotLog::add(const Simulation& sim, bool changed) {
    Snapshot s = sim.snapshot();
    const std::size_t need = s.bytes();
    // Thin while it helps: once the grid is coarser than the run is long, only the first
    // snapshot and the changes of settings are left.
    while (bytes_ + need > cap_ && !log_.empty() && stride_ <= log_.back().step) thin();
    if (!changed && s.step % stride_ != 0) return;  // off the thinned grid
    if (bytes_ + need > cap_) {
        full_ = true;
        // The steps from here on ran settings the log does not hold.
        if (changed) exactUntil_ = std::min(exactUntil_, s.step - 1);
        return;
    }
    bytes_ += need;
    log_.push_back(std::move(s));
}

bool SnapshotLog::thin() {
    stride_ *= 2;
    ++thinnings_;
    const std::size_t before = log_.size();
    std::vector<Snapshot> kept;
    kept.reserve(log_.size());
    bytes_ = 0;
    for (Snapshot& s : log_) {
        // A snapshot off the new grid goes unless the settings changed there.
        const bool keep =
            kept.empty() || s.step % stride_ == 0 || s.scenario != kept.back().scenario;
        if (!keep) continue;
        bytes_ += s.bytes();
        kept.push_back(std::move(s));
    }
    log_ = std::move(kept);
    return log_.size() < before;
}

const Snapshot* SnapshotLog::atOrBefore(long step) const {
    const auto it = std::upper_bound(log_.begin(), log_.end(), step,
                                     [](long n, const Snapshot& s) { return n < s.step; });
    return it == log_.begin() ? nullptr : &*std::prev(it);
}

void SnapshotLog::dropAfter(long step) {
    while (!log_.empty() && log_.back().step > step) {
        bytes_ -= log_.back().bytes();
        log_.pop_back();
    }
    full_ = false;
    if (exactUntil_ >= step) exactUntil_ = std::numeric_limits<long>::max();
}

void SnapshotLog::clear() {
    log_.clear();
    bytes_ = 0;
    stride_ = 0;
    thinnings_ = 0;
    full_ = false;
    exactUntil_ = std::numeric_limits<long>::max();
}

Snapshot seek(const SnapshotLog& log, long step) {
    const auto refuse = [step](const std::string& why) {
        return std::out_of_range("seek to step " + std::to_string(step) + ": " + why);
    };
    if (step > log.exactUntil())
        throw refuse("the settings changed at step " + std::to_string(log.exactUntil() + 1) +
                     " while the snapshot log was full");
    const Snapshot* from = log.atOrBefore(step);
    if (!from) throw refuse("no snapshot at or before it");
    Simulation scratch(from->scenario, 0);  // no recording: the sample is in the snapshot
    scratch.restore(*from);
    while (scratch.stepCount() < step && scratch.status() != RunStatus::Diverged) scratch.step();
    if (scratch.stepCount() < step)
        throw refuse("the run diverged at step " + std::to_string(scratch.stepCount()));
    return scratch.snapshot();
}

}  // namespace sa
