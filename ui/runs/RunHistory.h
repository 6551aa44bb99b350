#pragma once
/// @file RunHistory.h
/// The whole run as the window received it, for the charts and for export.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "sim/Sample.h"

namespace sa::ui {

/// Every sample since the last reset, up to a cap. A Sample is 248 bytes (with the
/// measured state and the applied torque), so the default cap of 120,000 samples
/// (2 simulated minutes at 1 kHz) is about 30 MB: a run of any length keeps the
/// window's memory bounded. Beyond the cap
/// the oldest half is dropped, so the charts keep scrolling; truncated() then
/// says the export no longer starts at t = 0 (the window says so once, in the
/// status bar). For longer complete records use `slidingarm run`, which streams.
class RunHistory {
  public:
    static constexpr std::size_t kDefaultCap = 120'000;
    explicit RunHistory(std::size_t cap = kDefaultCap)
        : cap_(cap < 2 ? 2 : cap), generation_(nextGeneration()) {}

    void clear() {
        samples_.clear();
        truncated_ = false;
        generation_ = nextGeneration();
    }
    void append(std::span<const Sample> batch);
    [[nodiscard]] const std::vector<Sample>& samples() const { return samples_; }
    [[nodiscard]] bool empty() const { return samples_.empty(); }
    [[nodiscard]] bool truncated() const { return truncated_; }
    [[nodiscard]] std::size_t cap() const { return cap_; }
    /// The samples with t ≥ from (binary search; samples are in time order).
    [[nodiscard]] std::span<const Sample> since(double from) const;
    /// Changes whenever the samples change other than by appending (a clear, the oldest
    /// dropped at the cap); unique over every history of the process. Between two
    /// changes, a sample keeps its index.
    [[nodiscard]] std::uint64_t generation() const { return generation_; }

  private:
    static std::uint64_t nextGeneration();

    std::size_t cap_;
    std::uint64_t generation_;
    std::vector<Sample> samples_;
    bool truncated_ = false;
};

}  // namespace sa::ui
