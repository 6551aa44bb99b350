#pragma once
/// @file Decimate.h
/// Thinning a run to what a chart can show: the picture stays the same, the point count drops.

#include <QList>
#include <QPointF>
#include <span>

#include "sim/Sample.h"

namespace sa::ui {

/// Reads one value of a sample, e.g. [](const Sample& s) { return s.e[0]; }.
using SampleValue = double (*)(const Sample&);

/// Min/max per pixel column: the samples in [t0, t1] are split into `columns`
/// equal time buckets and each bucket contributes its smallest and largest
/// value, in time order, so spikes (chattering) survive decimation.
/// At most 2 × columns points; every sample when there are fewer than that.
QList<QPointF> decimateMinMax(std::span<const Sample> samples, SampleValue value, double t0,
                              double t1, int columns);

/// A curve y(x) with no time axis (a phase plane): every k-th sample so that at
/// most maxPoints remain, always keeping the last one.
QList<QPointF> decimateStride(std::span<const Sample> samples, SampleValue x, SampleValue y,
                              int maxPoints);

}  // namespace sa::ui
