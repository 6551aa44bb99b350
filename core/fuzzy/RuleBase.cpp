#include "fuzzy/RuleBase.h"

#include <array>
#include <cassert>
#include <stdexcept>

namespace sa {

std::vector<It2Set> uniformPartition(double lo, double hi, int n, double fou) {
    if (n < 2) throw std::invalid_argument("uniformPartition: need at least 2 sets");
    if (!(lo < hi)) throw std::invalid_argument("uniformPartition: need lo < hi");
    // Spacing w = (hi − lo)/(n − 1): with fou = 0 neighbouring triangles cross at
    // 1/2 and the memberships sum to one (a partition of unity).
    const double w = (hi - lo) / (n - 1);
    std::vector<It2Set> sets;
    sets.reserve(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        const double c = (i == n - 1) ? hi : lo + i * w;
        It2Set s = makeIt2Triangle(c, w, fou);
        // The outer sets are shoulders, so an input beyond the partition still fires them.
        if (i == 0) s.upper.leftShoulder = s.lower.leftShoulder = true;
        if (i == n - 1) s.upper.rightShoulder = s.lower.rightShoulder = true;
        sets.push_back(s);
    }
    return sets;
}

GridRuleBase::GridRuleBase(std::vector<It2Set> setsA, std::vector<It2Set> setsB)
    : a_(std::move(setsA)), b_(std::move(setsB)) {
    pairsA_ = std::vector<SetPair>(a_.begin(), a_.end());
    pairsB_ = std::vector<SetPair>(b_.begin(), b_.end());
}

void GridRuleBase::fire(double x1, double x2, std::vector<Firing>& out) const {
    out.resize(static_cast<std::size_t>(size()));
    fire(x1, x2, std::span<Firing>(out));
}

void GridRuleBase::fire(double x1, double x2, std::span<Firing> out) const {
    assert(out.size() >= static_cast<std::size_t>(size()));
    std::size_t k = 0;
    for (const It2Set& a : a_) {
        const double la = a.mu_lower(x1), ua = a.mu_upper(x1);
        for (const It2Set& b : b_) {
            out[k++] = Firing{la * b.mu_lower(x2), ua * b.mu_upper(x2)};  // product t-norm
        }
    }
}

void GridRuleBase::fire(double x1, double x2, std::span<double> lower,
                        std::span<double> upper) const {
    assert(lower.size() >= static_cast<std::size_t>(size()));
    assert(upper.size() >= static_cast<std::size_t>(size()));
    // The second input's memberships once, not once per set of the first (the control
    // step's path; at most kMaxSets sets per input take the stack buffer). SetPair gives
    // each set's lower and upper membership at once, the same numbers as the sets'.
    constexpr std::size_t kMaxSets = 16;
    std::array<double, kMaxSets> lb, ub;
    if (pairsB_.size() > kMaxSets) {
        fireSlow(x1, x2, lower, upper);
        return;
    }
    for (std::size_t j = 0; j < pairsB_.size(); ++j) pairsB_[j].memberships(x2, lb[j], ub[j]);
    std::size_t k = 0;
    for (const SetPair& a : pairsA_) {
        double la = 0.0, ua = 0.0;
        a.memberships(x1, la, ua);
        for (std::size_t j = 0; j < pairsB_.size(); ++j) {
            lower[k] = la * lb[j];  // product t-norm
            upper[k] = ua * ub[j];
            ++k;
        }
    }
}

void GridRuleBase::fireSlow(double x1, double x2, std::span<double> lower,
                            std::span<double> upper) const {
    std::size_t k = 0;
    for (const It2Set& a : a_) {
        const double la = a.mu_lower(x1), ua = a.mu_upper(x1);
        for (const It2Set& b : b_) {
            lower[k] = la * b.mu_lower(x2);
            upper[k] = ua * b.mu_upper(x2);
            ++k;
        }
    }
}

}  // namespace sa
