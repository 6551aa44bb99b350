#pragma once
/// @file NiceTicks.h
/// Axis ticks at round numbers, 1, 2 or 5 × 10ⁿ apart, each computed as an integer
/// times the step (never by summing steps, which prints -2.77556e-17 for zero) and
/// printed with the decimals the step needs, zero as "0".

#include <QString>
#include <functional>
#include <vector>

namespace sa::ui {

/// The smallest of 1, 2 or 5 × 10ⁿ not below x (x > 0).
[[nodiscard]] double niceStep(double x);

/// The ticks of an axis: values k · step inside its range, in increasing order.
struct Ticks {
    double step = 1.0;
    std::vector<double> values;
};

/// The multiples of the finest 1, 2 or 5 × 10ⁿ step that leaves at most maxTicks
/// (≥ 2) of them in [lo, hi]; ends within 10⁻⁹ of a step count as inside.
[[nodiscard]] Ticks niceTicks(double lo, double hi, int maxTicks);

/// An axis' ends and its ticks.
struct AxisTicks {
    double lo = 0.0, hi = 1.0;
    Ticks ticks;
};

/// The finest 1, 2 or 5 × 10ⁿ step (at most maxTicks ticks) whose ticks fits()
/// accepts, for data in [lo, hi]. roundEnds: the ends round out to half steps (to
/// whole steps when that alone leaves two ticks), for an axis whose range is free;
/// otherwise they stay. An empty span grows to one unit.
[[nodiscard]] AxisTicks fitTicks(double lo, double hi, bool roundEnds,
                                 const std::function<bool(const Ticks&)>& fits, int maxTicks = 11);

/// A tick value v (a multiple of step) as its label: as many decimals as the step
/// has ("0.25" for step 0.05, "10" for step 5), zero as "0", and the shortest
/// exponent form for steps below 10⁻⁴ or values of 10⁶ and more.
[[nodiscard]] QString tickLabel(double v, double step);

}  // namespace sa::ui
