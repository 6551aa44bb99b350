#pragma once
/// @file PlotSamples.h
/// What the charts of a whole run need, kept while the run streams: memory bounded
/// by the figure's width, whatever the run's length.

#include <array>
#include <vector>

#include "plot/Decimate.h"
#include "sim/Sample.h"

namespace sa::ui {

/// Splits [0, duration] into `buckets` equal slices and keeps, of each, its first
/// sample and the samples where each charted value (q, q_d, e, τ, S of both joints)
/// is smallest and largest. The charts decimate to min/max per pixel column, so with
/// several buckets per column the kept samples draw the curve the whole run would.
/// Memory: at most buckets × 21 samples.
class PlotSamples {
  public:
    static constexpr int kDefaultBuckets = 2048;

    explicit PlotSamples(double duration, int buckets = kDefaultBuckets);
    void add(const Sample& s);
    /// The kept samples in time order, each once.
    [[nodiscard]] std::vector<Sample> samples() const;
    /// Samples added so far (not kept).
    [[nodiscard]] long added() const { return added_; }

  private:
    static constexpr int kValues = 10;
    struct Bucket {
        bool used = false;
        Sample first;
        std::array<Sample, kValues> lo, hi;
    };
    static const std::array<SampleValue, kValues>& values();
    double scale_;
    std::vector<Bucket> buckets_;
    long added_ = 0;
};

}  // namespace sa::ui
