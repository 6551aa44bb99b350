#include "math/Ranking.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

#include "math/SignedRank.h"

namespace sa {

namespace {

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Holm: the k-th smallest of m p-values is multiplied by m − k + 1 (k from 1), and the
// adjusted values are made non-decreasing in that order and capped at 1.
void holm(std::vector<PairComparison>& pairs) {
    std::vector<std::size_t> order(pairs.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) {
        return pairs[i].pValue < pairs[j].pValue;
    });
    const double m = double(pairs.size());
    double running = 0.0;
    for (std::size_t k = 0; k < order.size(); ++k) {
        PairComparison& c = pairs[order[k]];
        running = std::max(running, std::min(1.0, (m - double(k)) * c.pValue));
        c.adjustedP = running;
    }
}

}  // namespace

Ranking rankLaws(std::span<const std::vector<double>> values, double level) {
    if (values.size() < 2)
        throw std::invalid_argument("ranking: " + std::to_string(values.size()) +
                                    " laws; it takes two or more");
    if (!(level > 0.0 && level < 1.0))
        throw std::invalid_argument("ranking: level " + std::to_string(level) +
                                    " must lie in (0, 1)");
    for (const auto& row : values)
        if (row.size() != values.front().size())
            throw std::invalid_argument("ranking: the laws were observed " +
                                        std::to_string(values.front().size()) + " and " +
                                        std::to_string(row.size()) + " times: they must pair");
    Ranking r;
    r.level = level;
    for (std::size_t a = 0; a < values.size(); ++a)
        for (std::size_t b = a + 1; b < values.size(); ++b) {
            PairComparison c{.a = a, .b = b};
            std::vector<double> d(values[a].size());
            for (std::size_t i = 0; i < d.size(); ++i) d[i] = values[a][i] - values[b][i];
            c.medianDifference = median(d);
            // All pairs equal: no evidence either way.
            if (std::any_of(d.begin(), d.end(), [](double x) { return x != 0.0; })) {
                const SignedRankResult t = signedRankTest(values[a], values[b]);
                c.pValue = t.pValue;
                c.aLower = t.wMinus > t.wPlus;
            }
            r.pairs.push_back(c);
        }
    holm(r.pairs);
    r.place.assign(values.size(), 1);
    for (PairComparison& c : r.pairs) {
        c.significant = c.adjustedP < level;
        if (!c.significant) continue;
        ++r.place[c.aLower ? c.b : c.a];  // the law with the larger values drops a place
    }
    return r;
}

}  // namespace sa
