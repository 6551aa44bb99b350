#pragma once
/// @file Recorder.h
/// Keeps every sample of a run for export, up to a documented cap.

#include <cstddef>
#include <vector>

#include "sim/Sample.h"

namespace sa {

/// The whole run, up to a cap. A Sample is 232 bytes, so the default cap of
/// 600,000 samples (10 simulated minutes at 1 kHz) is about 140 MB; beyond the
/// cap recording stops, the run goes on, and truncated() says so.
class Recorder {
  public:
    static constexpr std::size_t kDefaultCap = 600'000;
    explicit Recorder(std::size_t cap = kDefaultCap) : cap_(cap) {}

    void clear() {
        samples_.clear();
        truncated_ = false;
    }
    /// Appends s, or sets truncated() when the cap is reached.
    void add(const Sample& s) {
        if (samples_.size() < cap_)
            samples_.push_back(s);
        else
            truncated_ = true;
    }
    /// Makes room for n samples (at most the cap) and touches the memory now: on
    /// some machines the first write to a fresh page costs ~10 µs, which would
    /// otherwise land on a control step every 24 samples.
    void reserve(std::size_t n) {
        n = n < cap_ ? n : cap_;
        if (samples_.capacity() >= n) return;
        const std::size_t kept = samples_.size();
        samples_.resize(n);
        samples_.resize(kept);
    }
    [[nodiscard]] const std::vector<Sample>& samples() const { return samples_; }
    [[nodiscard]] bool truncated() const { return truncated_; }
    [[nodiscard]] std::size_t cap() const { return cap_; }

  private:
    std::size_t cap_;
    std::vector<Sample> samples_;
    bool truncated_ = false;
};

}  // namespace sa
