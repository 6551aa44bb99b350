#pragma once
/// @file Convergence.h
/// When a search has stopped improving: the rule that ends a tuning before its cap.

#include <cstddef>
#include <span>

namespace sa {

/// True when the best feasible objective so far, one value per evaluation (NaN while no
/// point was feasible), has improved by no more than `tolerance` relative to its value
/// `window` evaluations earlier: best[n − window] − best[n] ≤ tolerance · |best[n − window]|,
/// n the last evaluation, once `window` evaluations followed the first feasible one. Never
/// with window 0, nor before a feasible point.
[[nodiscard]] bool hasConverged(std::span<const double> bestFeasible, std::size_t window,
                                double tolerance);

}  // namespace sa
