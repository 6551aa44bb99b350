#pragma once
/// @file Ranking.h
/// A ranking of several laws over the same paired observations (validation scenarios ×
/// seeds) that ties laws whose difference is not significant: every two laws compared by
/// the signed-rank test, the p-values corrected for the number of comparisons by Holm's
/// step-down method (Holm 1979), which holds the family-wise error rate at the level.

#include <cstddef>
#include <span>
#include <vector>

namespace sa {

/// One comparison of two laws (indices into the input), a before b.
struct PairComparison {
    std::size_t a = 0, b = 0;
    double medianDifference = 0.0;  ///< median of a − b over the pairs (< 0: a is lower)
    double pValue = 1.0;            ///< the signed-rank test's, two-sided
    double adjustedP = 1.0;         ///< Holm's, over all the pairs
    bool significant = false;       ///< adjustedP < level
    bool aLower = false;  ///< a's values are the lower ones (its signed ranks W⁻ > W⁺)
};

/// Each law's place: 1 + the number of laws significantly lower than it, so laws that no
/// test separates share a place (and a place may be skipped after a tie, as in sport).
struct Ranking {
    std::vector<std::size_t> place;     ///< per law, 1 = best
    std::vector<PairComparison> pairs;  ///< every a < b, in order (0,1), (0,2), … (1,2), …
    double level = 0.05;
};

/// Ranks laws by `values[law][observation]`, lower better, every law observed on the same
/// observations in the same order. Throws std::invalid_argument for fewer than two laws,
/// rows of unequal length, a level outside (0, 1) or a non-finite value.
[[nodiscard]] Ranking rankLaws(std::span<const std::vector<double>> values, double level = 0.05);

}  // namespace sa
