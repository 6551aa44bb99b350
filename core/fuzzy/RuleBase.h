#pragma once
/// @file RuleBase.h
/// A grid rule base over two inputs with the product t-norm (paper, section II).

#include <span>
#include <vector>

#include "fuzzy/It2Set.h"
#include "fuzzy/SetPair.h"

namespace sa {

/// The firing interval [f_lower, f_upper] of one rule.
struct Firing {
    double lower = 0.0;
    double upper = 0.0;
};

/// Uniform partition of [lo, hi] into n IT2 triangles, the outer two shoulders.
std::vector<It2Set> uniformPartition(double lo, double hi, int n, double fou);

/// All combinations of the sets of two inputs: rule (i, j) is
/// "IF x1 is A_i and x2 is B_j"; index i * setsB + j.
class GridRuleBase {
  public:
    GridRuleBase(std::vector<It2Set> setsA, std::vector<It2Set> setsB);

    [[nodiscard]] int size() const { return static_cast<int>(a_.size() * b_.size()); }
    [[nodiscard]] const std::vector<It2Set>& setsA() const { return a_; }
    [[nodiscard]] const std::vector<It2Set>& setsB() const { return b_; }

    /// Product t-norm: lower = Π lower MFs, upper = Π upper MFs; writes size() firings.
    void fire(double x1, double x2, std::vector<Firing>& out) const;
    /// The same into caller-owned storage of at least size() entries (no allocation).
    void fire(double x1, double x2, std::span<Firing> out) const;
    /// The same as separate lower and upper firings, the layout typeReduce takes.
    void fire(double x1, double x2, std::span<double> lower, std::span<double> upper) const;

  private:
    void fireSlow(double x1, double x2, std::span<double> lower, std::span<double> upper) const;
    std::vector<It2Set> a_, b_;
    std::vector<SetPair> pairsA_, pairsB_;  // the same sets, for the hot path
};

}  // namespace sa
