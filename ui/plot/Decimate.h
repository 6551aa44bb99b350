#pragma once
/// @file Decimate.h
/// Thinning a run to what a chart can show: the picture stays the same, the point count drops.

#include <QList>
#include <QPointF>
#include <span>
#include <vector>

#include "sim/Sample.h"

namespace sa::ui {

/// Reads one value of a sample, e.g. [](const Sample& s) { return s.e[0]; }.
using SampleValue = double (*)(const Sample&);

/// Min/max per pixel column, for several values of the same samples in one pass
/// over them. A column is (t1 − t0) / columns seconds wide and columns sit on a
/// fixed time grid, column k = ⌊t · (columns / (t1 − t0))⌋, so a scrolling window
/// keeps its columns from frame to frame and the curve does not shimmer. Each
/// column contributes its smallest and largest value, in time order, so spikes
/// (chattering) survive decimation. The samples with t in [t0, t1] touch at most
/// columns + 1 columns: at most 2 × (columns + 1) points per value, and every
/// sample when there are no more than 2 × columns of them.
std::vector<QList<QPointF>> decimateMinMax(std::span<const Sample> samples,
                                           std::span<const SampleValue> values, double t0,
                                           double t1, int columns);

/// One column's extremes for one value: one point, or two in time order.
struct ColumnPoints {
    QPointF p[2];
    int n = 0;
};

/// The column of decimateMinMax that starts at samples[i] (column ⌊t · perSecond⌋ of
/// that sample): each value's extremes into out[k]; returns the index after the column.
std::size_t minMaxColumn(std::span<const Sample> samples, std::size_t i, double perSecond,
                         std::span<const SampleValue> values, std::span<ColumnPoints> out);

/// The same for one value.
QList<QPointF> decimateMinMax(std::span<const Sample> samples, SampleValue value, double t0,
                              double t1, int columns);

/// A curve y(x) with no time axis (a phase plane): every k-th sample so that at
/// most maxPoints remain, always keeping the last one.
QList<QPointF> decimateStride(std::span<const Sample> samples, SampleValue x, SampleValue y,
                              int maxPoints);

}  // namespace sa::ui
