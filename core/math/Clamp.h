#pragma once
/// @file Clamp.h
/// Clamps without branches, for values whose side of the bound a noisy run changes at
/// random: a mispredicted branch costs more than the comparison (docs/performance.md).

#include <algorithm>
#include <cmath>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace sa {

/// x clamped to [lo, hi] (lo ≤ hi), equal to x > hi ? hi : (x < lo ? lo : x) for every x,
/// NaN and signed zeros included. With SSE2 the clamp itself is minsd and maxsd, which GCC
/// does not emit for the ternary form because of their NaN rule; the NaN test before them
/// is never taken in a run that has not diverged.
inline double clampNoBranch(double x, double lo, double hi) {
    if (std::isnan(x)) return x;
#if defined(__SSE2__)
    // minsd a, b is a < b ? a : b and maxsd a, b is a > b ? a : b.
    const __m128d lower = _mm_min_sd(_mm_set_sd(x), _mm_set_sd(hi));
    return _mm_cvtsd_f64(_mm_max_sd(lower, _mm_set_sd(lo)));
#else
    return x > hi ? hi : (x < lo ? lo : x);
#endif
}

}  // namespace sa
