#pragma once
/// @file ClopperPearson.h
/// The exact (Clopper–Pearson) confidence interval of a binomial proportion: the
/// fraction of Monte Carlo runs that meet a specification.

#include <cstddef>

namespace sa {

/// A proportion k/n and its two-sided interval.
struct ProportionInterval {
    double estimate = 0.0;  ///< k / n
    double lower = 0.0, upper = 1.0;
};

/// The interval of confidence `level` (0.95 for 95 %) for k successes in n trials:
/// lower = B⁻¹(α/2; k, n−k+1) and upper = B⁻¹(1−α/2; k+1, n−k), B⁻¹ the beta quantile,
/// with lower = 0 when k = 0 and upper = 1 when k = n. Needs n ≥ 1, k ≤ n and
/// 0 < level < 1; throws std::invalid_argument otherwise.
[[nodiscard]] ProportionInterval clopperPearson(std::size_t k, std::size_t n, double level = 0.95);

}  // namespace sa
