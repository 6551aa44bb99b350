#pragma once
/// @file Vec.h
/// The small fixed-size vector and matrix types every room of the core uses.

#include <Eigen/Core>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace sa {

using Vec2 = Eigen::Vector2d;
using Mat2 = Eigen::Matrix2d;

/// The vector (a, b) put together in a register. Vec2(a, b) on two numbers just computed
/// makes GCC store them one by one and load the pair back as one vector, which waits for
/// both stores (a failed store forwarding, some ten cycles); on the RK4 stages' chain that
/// cost more than their arithmetic (docs/performance.md). The same bits as Vec2(a, b).
[[nodiscard]] inline Vec2 packed(double a, double b) {
#if defined(__SSE2__)
    Vec2 v;
    _mm_store_pd(v.data(), _mm_setr_pd(a, b));
    return v;
#else
    return {a, b};
#endif
}

}  // namespace sa
