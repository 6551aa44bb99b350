// Type reduction of an interval type-2 rule base (paper, section II; docs/model.md §3).
//
// Every reducer here works on rules i = 1..N with consequent interval
// [yl_i, yr_i] and firing interval [lower_i, upper_i], 0 <= lower_i <= upper_i.
//
// The exact reducers (KM, EKM, EIASC) compute
//   y_l = min  Σ yl_i f_i / Σ f_i,   y_r = max  Σ yr_i f_i / Σ f_i,
// over f_i ∈ [lower_i, upper_i]. With the consequents sorted ascending the
// minimum takes f_i = upper_i below a switch point and lower_i above it (the
// maximum the reverse), and the switch point k satisfies y_k <= y_l <= y_{k+1}.
// Rules with upper_i = 0 contribute to neither sum and are dropped first; after
// that every candidate keeps at least one rule at its upper firing, so no
// denominator is zero even when every lower firing is zero.
//
// Documented edge cases:
//  - no rule fires (every upper_i = 0): fired = false and l = r = 0.
//  - one rule fires: every reducer returns that rule's consequent.
//  - the paper's y_l (eq. 1) when every lower firing is zero: its denominator
//    vanishes, so y_l falls back to the upper firings, Σ yl_i upper_i / Σ upper_i.
//    That is still a weighted average over the firing box, so it stays inside
//    the exact interval, and it is continuous with the type-1 limit.
//  - Nie–Tan and Type1 are crisp: l = r = their value, with the consequent
//    centres (yl_i + yr_i)/2 as crisp consequents.
//
// No allocation for N <= kStackRules (the fuzzy nominal model has at most 49
// rules): sort indices and the sorted copies live in std::array buffers.
// Larger rule bases take a slower path that allocates its buffers.
#include "fuzzy/TypeReducer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace sa {

namespace {

constexpr std::size_t kStackRules = 64;

/// The rules that fire (upper > 0), sorted ascending by consequent y.
struct Sorted {
    const double* y;
    const double* lo;
    const double* up;
    int n;
};

/// Switch point for a trial value v: the number of sorted consequents <= v,
/// kept in [1, n − 1] so each candidate has a rule at its upper firing.
int switchPoint(const Sorted& s, double v) {
    int k = 0;
    while (k < s.n && s.y[k] <= v) ++k;
    return std::clamp(k, 1, s.n - 1);
}

/// Σ y f / Σ f with f = upper for the first k rules and lower for the rest
/// (left = true: the y_l candidate), or the reverse (the y_r candidate).
double candidate(const Sorted& s, int k, bool left) {
    double num = 0.0, den = 0.0;
    for (int i = 0; i < s.n; ++i) {
        const double f = ((i < k) == left) ? s.up[i] : s.lo[i];
        num += s.y[i] * f;
        den += f;
    }
    return num / den;
}

/// The extreme by scanning every switch point: a guard only, never reached in
/// the tests (KM and EKM converge in at most N iterations).
double scan(const Sorted& s, bool left) {
    double best = candidate(s, 1, left);
    for (int k = 2; k < s.n; ++k) {
        const double v = candidate(s, k, left);
        best = left ? std::min(best, v) : std::max(best, v);
    }
    return best;
}

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Each KM/EKM step moves y_l down and y_r up (Mendel's monotonicity). Among tied
/// consequents rounding can flip the switch point back and forth between values
/// equal to the last bit, so a step that does not improve ends the iteration.
bool improves(double v, double best, bool left) {
    return left ? v < best : v > best;
}

/// Karnik–Mendel: start from the mid firings, move the switch point to where
/// the current value falls among the consequents, stop when it stays put.
double karnikMendel(const Sorted& s, bool left) {
    double num = 0.0, den = 0.0;
    for (int i = 0; i < s.n; ++i) {
        const double f = 0.5 * (s.lo[i] + s.up[i]);
        num += s.y[i] * f;
        den += f;
    }
    int k = switchPoint(s, num / den);
    double best = left ? kInf : -kInf;
    for (int it = 0; it <= s.n; ++it) {
        const double v = candidate(s, k, left);
        if (!improves(v, best, left)) return best;
        best = v;
        const int next = switchPoint(s, v);
        if (next == k) return v;
        k = next;
    }
    return scan(s, left);
}

/// Enhanced KM (Wu & Mendel 2009): start at k = round(N/2.4) (left) or
/// round(N/1.7) (right) and update the sums only over the rules that switch.
double enhancedKarnikMendel(const Sorted& s, bool left) {
    const double start = left ? s.n / 2.4 : s.n / 1.7;
    int k = std::clamp(static_cast<int>(std::lround(start)), 1, s.n - 1);
    double a = 0.0, b = 0.0;
    for (int i = 0; i < s.n; ++i) {
        const double f = ((i < k) == left) ? s.up[i] : s.lo[i];
        a += s.y[i] * f;
        b += f;
    }
    double v = a / b;
    double best = v;
    for (int it = 0; it <= s.n; ++it) {
        const int next = switchPoint(s, v);
        if (next == k) return v;
        // Rules min(k, next) .. max(k, next) − 1 change side. Moving the switch point
        // up turns them to upper firings on the left, to lower firings on the right.
        const double sign = ((next > k) == left) ? 1.0 : -1.0;
        for (int i = std::min(k, next); i < std::max(k, next); ++i) {
            const double d = s.up[i] - s.lo[i];
            a += sign * s.y[i] * d;
            b += sign * d;
        }
        k = next;
        v = a / b;
        if (!improves(v, best, left)) return best;
        best = v;
    }
    return scan(s, left);
}

/// EIASC (Wu & Nie 2011): from all lower firings, raise one rule at a time to
/// its upper firing, from the smallest consequent (left) or the largest
/// (right), until the next rule's consequent lies beyond the current value.
double eiasc(const Sorted& s, bool left) {
    double a = 0.0, b = 0.0;
    for (int i = 0; i < s.n; ++i) {
        a += s.y[i] * s.lo[i];
        b += s.lo[i];
    }
    if (left) {
        for (int k = 0;; ++k) {
            const double d = s.up[k] - s.lo[k];
            a += s.y[k] * d;
            b += d;
            const double v = a / b;  // b >= upper_0 > 0
            if (k == s.n - 1 || v <= s.y[k + 1]) return v;
        }
    }
    for (int k = s.n - 1;; --k) {
        const double d = s.up[k] - s.lo[k];
        a += s.y[k] * d;
        b += d;
        const double v = a / b;
        if (k == 0 || v >= s.y[k - 1]) return v;
    }
}

/// Fixed-capacity storage for the sorted, compacted rules; heap only above kStackRules.
class SortBuffer {
  public:
    explicit SortBuffer(std::size_t n) {
        if (n > kStackRules) {
            heapIdx_.resize(n);
            heap_.resize(3 * n);
        }
        idx_ = n > kStackRules ? heapIdx_.data() : stackIdx_.data();
        data_ = n > kStackRules ? heap_.data() : stack_.data();
        cap_ = n;
    }

    Sorted sort(std::span<const double> y, std::span<const double> lo, std::span<const double> up) {
        int n = 0;
        for (std::size_t i = 0; i < y.size(); ++i)
            if (up[i] > 0.0) idx_[n++] = static_cast<int>(i);
        std::sort(idx_, idx_ + n,
                  [&](int a, int b) { return y[a] < y[b] || (y[a] == y[b] && a < b); });
        double* ys = data_;
        double* ls = data_ + cap_;
        double* us = data_ + 2 * cap_;
        for (int j = 0; j < n; ++j) {
            ys[j] = y[idx_[j]];
            ls[j] = lo[idx_[j]];
            us[j] = up[idx_[j]];
        }
        return Sorted{ys, ls, us, n};
    }

  private:
    std::array<int, kStackRules> stackIdx_;
    std::array<double, 3 * kStackRules> stack_;
    std::vector<int> heapIdx_;
    std::vector<double> heap_;
    int* idx_ = nullptr;
    double* data_ = nullptr;
    std::size_t cap_ = 0;
};

double exactExtreme(TypeReducerKind kind, const Sorted& s, bool left) {
    if (s.n == 1) return s.y[0];
    switch (kind) {
        case TypeReducerKind::KarnikMendel:
            return karnikMendel(s, left);
        case TypeReducerKind::EnhancedKM:
            return enhancedKarnikMendel(s, left);
        default:
            return eiasc(s, left);
    }
}

}  // namespace

std::string_view toString(TypeReducerKind k) {
    return kTypeReducerNames.nameOf(k);
}

bool parseTypeReducer(std::string_view s, TypeReducerKind& out) {
    return kTypeReducerNames.parse(s, out);
}

Interval typeReduce(TypeReducerKind kind, std::span<const double> yl, std::span<const double> yr,
                    std::span<const double> lower, std::span<const double> upper) {
    const std::size_t n = yl.size();
    if (yr.size() != n || lower.size() != n || upper.size() != n)
        throw std::invalid_argument("typeReduce: consequents and firings differ in length");

    double sumL = 0.0, sumU = 0.0, lowL = 0.0, lowU = 0.0, upR = 0.0, midL = 0.0, midU = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        sumL += lower[i];
        sumU += upper[i];
        lowL += yl[i] * lower[i];
        lowU += yl[i] * upper[i];
        upR += yr[i] * upper[i];
        const double c = 0.5 * (yl[i] + yr[i]);
        midL += c * lower[i];
        midU += c * upper[i];
    }
    if (!(sumU > 0.0)) return Interval{0.0, 0.0, false};  // no rule fires

    switch (kind) {
        case TypeReducerKind::Paper: {
            // eq. (1); the fallback for Σ lower = 0 is documented at the top of the file.
            const double l = sumL > 0.0 ? lowL / sumL : lowU / sumU;
            return Interval{l, upR / sumU, true};
        }
        case TypeReducerKind::NieTan: {
            // Nie & Tan 2008: the mean firing (lower + upper)/2 as type-1 weights.
            const double v = (midL + midU) / (sumL + sumU);
            return Interval{v, v, true};
        }
        case TypeReducerKind::Type1: {
            const double v = midU / sumU;
            return Interval{v, v, true};
        }
        case TypeReducerKind::KarnikMendel:
        case TypeReducerKind::EnhancedKM:
        case TypeReducerKind::Eiasc:
            break;
    }

    SortBuffer buf(n);
    Interval out;
    const Sorted byLeft = buf.sort(yl, lower, upper);
    out.l = exactExtreme(kind, byLeft, true);
    // Crisp consequents (yl and yr the same array, as in the nominal model) need one sort.
    out.r = exactExtreme(kind, yl.data() == yr.data() ? byLeft : buf.sort(yr, lower, upper), false);
    return out;
}

double defuzzify(TypeReducerKind kind, std::span<const double> yl, std::span<const double> yr,
                 std::span<const double> lower, std::span<const double> upper) {
    return typeReduce(kind, yl, yr, lower, upper).mid();  // eq. (2)
}

bool linearWeights(TypeReducerKind kind, std::span<const double> lower,
                   std::span<const double> upper, std::span<double> w) {
    const std::size_t n = lower.size();
    if (upper.size() != n || w.size() < n)
        throw std::invalid_argument("linearWeights: firings and weights differ in length");
    double sumL = 0.0, sumU = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        sumL += lower[i];
        sumU += upper[i];
    }
    // w = a lower + b upper; the coefficients follow typeReduce's cases above.
    double a = 0.0, b = 0.0;
    switch (kind) {
        case TypeReducerKind::Paper:
            // eq. (1)-(2): (Σ y lower / Σ lower + Σ y upper / Σ upper) / 2, with the same
            // fallback to the upper firings when every lower firing is zero.
            a = sumL > 0.0 ? 0.5 / sumL : 0.0;
            b = sumL > 0.0 ? 0.5 / sumU : 1.0 / sumU;
            break;
        case TypeReducerKind::NieTan:
            a = b = 1.0 / (sumL + sumU);
            break;
        case TypeReducerKind::Type1:
            b = 1.0 / sumU;
            break;
        case TypeReducerKind::KarnikMendel:
        case TypeReducerKind::EnhancedKM:
        case TypeReducerKind::Eiasc:
            return false;
    }
    if (!(sumU > 0.0)) a = b = 0.0;  // no rule fires: the output is 0 by definition
    for (std::size_t i = 0; i < n; ++i) w[i] = a * lower[i] + b * upper[i];
    return true;
}

}  // namespace sa
