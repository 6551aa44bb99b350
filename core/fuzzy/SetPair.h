#pragma once
/// @file SetPair.h
/// An IT2 set's lower and upper membership functions evaluated together and without
/// branches: the rule base's hot path (docs/performance.md).

#include <cstdint>

#include "fuzzy/It2Set.h"

namespace sa {

/// The two triangles of an It2Set side by side (index 0 the lower, 1 the upper), with what
/// Triangle::operator() decides per call worked out once: the slopes' denominators and
/// whether each side is flat (a shoulder, or a foot on the apex).
struct alignas(16) SetPair {
    double left[2], peak[2], right[2], height[2];
    double riseDen[2];           ///< peak − left
    double fallDen[2];           ///< right − peak
    std::uint64_t flatLeft[2];   ///< all bits set where the side below the apex is flat
    std::uint64_t flatRight[2];  ///< the same above the apex

    explicit SetPair(const It2Set& s);

    /// lower(x) and upper(x), the same bits as It2Set::mu_lower and mu_upper for every x
    /// (NaN included).
    void memberships(double x, double& lower, double& upper) const;
};

}  // namespace sa
