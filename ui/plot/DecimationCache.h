#pragma once
/// @file DecimationCache.h
/// decimateMinMax of a growing run, frame after frame, reading only what is new.

#include <QList>
#include <QPointF>
#include <cstdint>
#include <deque>
#include <span>
#include <vector>

#include "plot/Decimate.h"
#include "sim/Sample.h"

namespace sa::ui {

/// The min/max columns (Decimate.h) of one run's history for a few values, kept between
/// frames. Columns sit on a fixed time grid, and samples only ever arrive after the
/// last one, so a column that a later sample has closed never changes: it is kept, and
/// a frame reads only the window's first column (which the window's start cuts) and
/// the samples from the first column still open. The curves equal
/// decimateMinMax(the samples with t ≥ t0, values, t0, t1, columns) exactly; a live
/// 60 s window at 1 kHz then costs a frame tens of samples instead of 60,000.
class DecimationCache {
  public:
    /// The values to decimate, e.g. {q₁, q₂}; kept for the cache's life.
    explicit DecimationCache(std::span<const SampleValue> values);

    /// The curves of history (the whole run, in time order) for the window [t0, t1] in
    /// `columns` columns. `generation` changes whenever history changed other than by
    /// appending (a reset, its oldest samples dropped): then everything is read again.
    std::vector<QList<QPointF>> decimate(std::span<const Sample> history, std::uint64_t generation,
                                         double t0, double t1, int columns);

    /// Samples the last decimate() read (what the cache saves, for tests).
    [[nodiscard]] std::size_t scanned() const { return scanned_; }

  private:
    // One closed column: where its samples start in the history, and its points.
    struct Column {
        std::size_t first = 0;
        std::vector<ColumnPoints> points;  // one per value
    };

    void forget();

    std::vector<SampleValue> values_;
    std::deque<Column> closed_;  // consecutive in the history, oldest first
    std::size_t open_ = 0;       // the first sample after the closed columns
    std::uint64_t generation_ = 0;
    double perSecond_ = 0.0;
    std::size_t scanned_ = 0;
};

}  // namespace sa::ui
