#pragma once
/// @file It2Set.h
/// Interval type-2 triangular fuzzy sets (paper, Fig. 2).

namespace sa {

/// A triangular membership function with apex at `peak`, feet at `left` and
/// `right` and height `height`. left == peak (or peak == right) makes a
/// shoulder that stays at `height` beyond the peak on that side.
struct Triangle {
    double left = -1.0;
    double peak = 0.0;
    double right = 1.0;
    double height = 1.0;
    bool leftShoulder = false;   ///< membership stays at height for x < peak
    bool rightShoulder = false;  ///< membership stays at height for x > peak

    [[nodiscard]] double operator()(double x) const {
        // Inline: the rule base evaluates it for every set at every control step.
        // A foot that coincides with the apex is a shoulder too: the slope formula
        // would divide by zero there, and a vertical edge means "full membership".
        if (x < peak) {
            if (leftShoulder || !(left < peak)) return height;
            if (x <= left) return 0.0;
            return height * (x - left) / (peak - left);
        }
        if (x > peak) {
            if (rightShoulder || !(peak < right)) return height;
            if (x >= right) return 0.0;
            return height * (right - x) / (right - peak);
        }
        return height;
    }
};

/// An interval type-2 set: the footprint of uncertainty between a lower and an
/// upper membership function, lower(x) ≤ upper(x) everywhere.
struct It2Set {
    Triangle upper;
    Triangle lower;

    /// The firing interval [lower(x), upper(x)] of a singleton input x.
    [[nodiscard]] double mu_lower(double x) const { return lower(x); }
    [[nodiscard]] double mu_upper(double x) const { return upper(x); }
};

/// A symmetric IT2 triangle centred at c with half-width w; the footprint
/// `fou` ∈ [0, 1) widens the upper support to w(1 + fou) and narrows the
/// lower one to w(1 − fou). fou = 0 gives a type-1 set (lower == upper).
It2Set makeIt2Triangle(double c, double w, double fou);

}  // namespace sa
