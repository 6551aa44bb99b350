#pragma once
/// @file ParetoFront.h
/// The non-dominated points of a set of two objectives to minimize (for a law: tracking
/// error against chattering): the honest answer to "which is best" when two goals pull apart.

#include <cstddef>
#include <span>
#include <vector>

namespace sa {

/// One candidate: its two objectives, both to be made small.
struct ParetoPoint {
    double x = 0.0;
    double y = 0.0;
};

/// The indices of the points no other point dominates (another is no worse in both and
/// better in one), ordered by x rising (and so y falling). Of equal points the first is
/// kept. Points with a non-finite objective are never on the front.
[[nodiscard]] std::vector<std::size_t> paretoFront(std::span<const ParetoPoint> points);

}  // namespace sa
