#pragma once
/// @file Recorder.h
/// Keeps every sample of a run for export, up to a documented cap.

#include <cstddef>
#include <vector>

#include "sim/Sample.h"

namespace sa {

/// The whole run, up to a cap. A Sample is 168 bytes, so the default cap of
/// 600,000 samples (10 simulated minutes at 1 kHz) is about 100 MB; beyond the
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
    void reserve(std::size_t n) { samples_.reserve(n < cap_ ? n : cap_); }
    [[nodiscard]] const std::vector<Sample>& samples() const { return samples_; }
    [[nodiscard]] bool truncated() const { return truncated_; }
    [[nodiscard]] std::size_t cap() const { return cap_; }

  private:
    std::size_t cap_;
    std::vector<Sample> samples_;
    bool truncated_ = false;
};

}  // namespace sa
