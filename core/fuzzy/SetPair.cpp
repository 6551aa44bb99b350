#include "fuzzy/SetPair.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace sa {

namespace {

std::uint64_t mask(bool b) {
    return b ? ~std::uint64_t{0} : 0;
}

}  // namespace

SetPair::SetPair(const It2Set& s) {
    const Triangle* t[2] = {&s.lower, &s.upper};
    for (int i = 0; i < 2; ++i) {
        left[i] = t[i]->left;
        peak[i] = t[i]->peak;
        right[i] = t[i]->right;
        height[i] = t[i]->height;
        riseDen[i] = t[i]->peak - t[i]->left;
        fallDen[i] = t[i]->right - t[i]->peak;
        flatLeft[i] = mask(t[i]->leftShoulder || !(t[i]->left < t[i]->peak));
        flatRight[i] = mask(t[i]->rightShoulder || !(t[i]->peak < t[i]->right));
    }
}

#if defined(__SSE2__)

void SetPair::memberships(double x, double& lower, double& upper) const {
    // Triangle::operator()'s three cases (below the apex, above it, on it or NaN) become
    // masks and one pick; the slope is computed for the side x lies on with the same
    // operations, height (x − left) / (peak − left) or height (right − x) / (right − peak).
    // Where the pick discards it, it may divide by zero: that raises no trap.
    const auto pick = [](__m128d m, __m128d a, __m128d b) {
        return _mm_or_pd(_mm_and_pd(m, a), _mm_andnot_pd(m, b));
    };
    const __m128d X = _mm_set1_pd(x);
    const __m128d L = _mm_load_pd(left), P = _mm_load_pd(peak), R = _mm_load_pd(right);
    const __m128d H = _mm_load_pd(height);
    const __m128d below = _mm_cmplt_pd(X, P), above = _mm_cmpgt_pd(X, P);
    const __m128d num = pick(below, _mm_sub_pd(X, L), _mm_sub_pd(R, X));
    const __m128d den = pick(below, _mm_load_pd(riseDen), _mm_load_pd(fallDen));
    const __m128d slope = _mm_div_pd(_mm_mul_pd(H, num), den);
    const auto bits = [](const std::uint64_t* m) {
        return _mm_castsi128_pd(_mm_load_si128(reinterpret_cast<const __m128i*>(m)));
    };
    const __m128d allBits = _mm_castsi128_pd(_mm_set1_epi64x(-1));
    const __m128d onApex = _mm_andnot_pd(_mm_or_pd(below, above), allBits);  // or NaN
    const __m128d flat = _mm_or_pd(
        _mm_or_pd(_mm_and_pd(below, bits(flatLeft)), _mm_and_pd(above, bits(flatRight))), onApex);
    const __m128d outside =
        _mm_or_pd(_mm_and_pd(below, _mm_cmple_pd(X, L)), _mm_and_pd(above, _mm_cmpge_pd(X, R)));
    const __m128d mu = pick(flat, H, _mm_andnot_pd(outside, slope));
    lower = _mm_cvtsd_f64(mu);
    upper = _mm_cvtsd_f64(_mm_unpackhi_pd(mu, mu));
}

#else

void SetPair::memberships(double x, double& lower, double& upper) const {
    // Without SSE2 the triangles' own branches: the same values.
    const auto one = [&](int i) {
        if (x < peak[i]) {
            if (flatLeft[i]) return height[i];
            if (x <= left[i]) return 0.0;
            return height[i] * (x - left[i]) / riseDen[i];
        }
        if (x > peak[i]) {
            if (flatRight[i]) return height[i];
            if (x >= right[i]) return 0.0;
            return height[i] * (right[i] - x) / fallDen[i];
        }
        return height[i];
    };
    lower = one(0);
    upper = one(1);
}

#endif

}  // namespace sa
