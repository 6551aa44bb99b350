#pragma once
/// @file SignedRank.h
/// Wilcoxon's signed-rank test of paired samples (Wilcoxon 1945): is the difference
/// between two laws over the same scenarios centred on zero? Used to compare laws over
/// validation scenarios × seeds, where the differences are neither normal nor independent
/// of scale, so a t-test would not serve.

#include <cstddef>
#include <span>

namespace sa {

/// How the p-value was found.
enum class SignedRankMethod {
    Exact,   ///< from the exact null distribution of W⁺ (n ≤ 50, no ties, no zero)
    Normal,  ///< from the normal approximation with the tie correction of the variance
};

/// The outcome of a two-sided test.
struct SignedRankResult {
    std::size_t n = 0;       ///< pairs used: those with a nonzero difference
    double wPlus = 0.0;      ///< sum of the ranks of |d| over the positive differences
    double wMinus = 0.0;     ///< the same over the negative ones
    double statistic = 0.0;  ///< min(W⁺, W⁻), the two-sided statistic
    double z = 0.0;          ///< (statistic − n(n+1)/4)/σ (Normal only; 0 for Exact)
    double pValue = 1.0;     ///< two-sided
    SignedRankMethod method = SignedRankMethod::Exact;
};

/// The two-sided test of the differences d = a − b. Zero differences are dropped
/// (Wilcoxon's own rule); equal |d| share their mean rank. Exact when at most 50 pairs are
/// left and no two |d| tie, else the normal approximation without continuity correction.
/// Throws std::invalid_argument when a and b differ in length, hold a non-finite value, or
/// every difference is zero.
[[nodiscard]] SignedRankResult signedRankTest(std::span<const double> a, std::span<const double> b);

/// The probability of W⁺ ≤ w under the null hypothesis for n pairs without ties: the
/// number of subsets of {1, …, n} with sum ≤ w, over 2ⁿ. Needs n ≤ 1000.
[[nodiscard]] double signedRankCdf(std::size_t n, double w);

}  // namespace sa
