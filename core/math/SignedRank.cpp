#include "math/SignedRank.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

namespace sa {

namespace {

constexpr std::size_t kExactLimit = 50;

// The number of subsets of {1, …, n} with each sum s, over 2ⁿ: the null distribution of W⁺
// (each rank's sign is a fair coin). Built one rank at a time, in doubles scaled by ½ per
// rank, so that nothing overflows.
std::vector<double> nullDistribution(std::size_t n) {
    const std::size_t top = n * (n + 1) / 2;
    std::vector<double> p(top + 1, 0.0);
    p[0] = 1.0;
    std::size_t reach = 0;
    for (std::size_t k = 1; k <= n; ++k) {
        reach += k;
        for (std::size_t s = reach; s >= k; --s) p[s] = 0.5 * (p[s] + p[s - k]);
        for (std::size_t s = 0; s < k; ++s) p[s] *= 0.5;
    }
    return p;
}

double normalUpperTail(double z) {
    return 0.5 * std::erfc(z / std::sqrt(2.0));
}

}  // namespace

double signedRankCdf(std::size_t n, double w) {
    if (n > 1000) throw std::invalid_argument("signed rank: n = " + std::to_string(n) + " > 1000");
    if (w < 0.0) return 0.0;
    const std::vector<double> p = nullDistribution(n);
    const auto last = static_cast<std::size_t>(std::min(std::floor(w), double(p.size() - 1)));
    double c = 0.0;
    for (std::size_t s = 0; s <= last; ++s) c += p[s];
    return std::min(c, 1.0);
}

SignedRankResult signedRankTest(std::span<const double> a, std::span<const double> b) {
    if (a.size() != b.size())
        throw std::invalid_argument("signed rank: " + std::to_string(a.size()) + " against " +
                                    std::to_string(b.size()) + " values: the samples must pair");
    std::vector<double> d;
    d.reserve(a.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (!std::isfinite(a[i]) || !std::isfinite(b[i]))
            throw std::invalid_argument("signed rank: pair " + std::to_string(i + 1) +
                                        " is not a finite number");
        if (a[i] != b[i]) d.push_back(a[i] - b[i]);
    }
    const std::size_t n = d.size();
    if (n == 0) throw std::invalid_argument("signed rank: every difference is zero");

    // Ranks of |d|, ties sharing their mean rank; t³ − t summed over the tie groups.
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(),
              [&](std::size_t i, std::size_t j) { return std::abs(d[i]) < std::abs(d[j]); });
    std::vector<double> rank(n);
    double tieSum = 0.0;
    for (std::size_t i = 0; i < n;) {
        std::size_t j = i + 1;
        while (j < n && std::abs(d[order[j]]) == std::abs(d[order[i]])) ++j;
        const double mean = 0.5 * double(i + 1 + j);  // ranks i+1 … j
        for (std::size_t k = i; k < j; ++k) rank[order[k]] = mean;
        const double t = double(j - i);
        tieSum += t * t * t - t;
        i = j;
    }

    SignedRankResult r;
    r.n = n;
    for (std::size_t i = 0; i < n; ++i) (d[i] > 0.0 ? r.wPlus : r.wMinus) += rank[i];
    r.statistic = std::min(r.wPlus, r.wMinus);
    const double nn = double(n);
    const double mean = nn * (nn + 1.0) / 4.0;
    if (n <= kExactLimit && tieSum == 0.0) {
        r.method = SignedRankMethod::Exact;
        // W⁺ is symmetric about its mean: the two-sided p is twice the smaller tail.
        if (r.wPlus == mean) {
            r.pValue = 1.0;
        } else {
            const std::vector<double> p = nullDistribution(n);
            const auto w = static_cast<std::size_t>(r.statistic);
            double tail = 0.0;
            for (std::size_t s = 0; s <= w; ++s) tail += p[s];
            r.pValue = std::min(1.0, 2.0 * tail);
        }
    } else {
        r.method = SignedRankMethod::Normal;
        const double var = (nn * (nn + 1.0) * (2.0 * nn + 1.0) - 0.5 * tieSum) / 24.0;
        r.z = (r.statistic - mean) / std::sqrt(var);
        r.pValue = std::min(1.0, 2.0 * normalUpperTail(std::abs(r.z)));
    }
    return r;
}

}  // namespace sa
