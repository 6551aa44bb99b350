#include "tune/Convergence.h"

#include <cmath>

namespace sa {

bool hasConverged(std::span<const double> bestFeasible, std::size_t window, double tolerance) {
    if (window == 0 || bestFeasible.size() <= window) return false;
    const double last = bestFeasible.back();
    const double before = bestFeasible[bestFeasible.size() - 1 - window];
    // NaN: the window reaches back before the first feasible point.
    if (std::isnan(before)) return false;
    return before - last <= tolerance * std::abs(before);
}

}  // namespace sa
