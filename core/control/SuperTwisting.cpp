#include "control/SuperTwisting.h"

#include <cmath>
#include <initializer_list>
#include <limits>

namespace sa {

namespace {

/// The smaller eigenvalue of the symmetric [[a, b], [b, c]].
double minEigen(double a, double b, double c) {
    return 0.5 * (a + c) - std::sqrt(0.25 * (a - c) * (a - c) + b * b);
}

}  // namespace

double StaCertificate::lyapunov(double s, double x2) const {
    const double z1 = std::copysign(std::sqrt(std::abs(s)), s);
    return p11 * z1 * z1 + 2.0 * p12 * z1 * x2 + p22 * x2 * x2;
}

double StaCertificate::timeBound(double s, double x2) const {
    if (!(gamma > 0.0)) return std::numeric_limits<double>::infinity();
    return 2.0 * std::sqrt(lyapunov(s, x2)) / gamma;
}

StaCertificate staCertificate(double k1, double k2, double L) {
    StaCertificate c;
    c.p11 = 0.5 * (4.0 * k2 + k1 * k1);
    c.p12 = -0.5 * k1;
    c.p22 = 1.0;
    // ζ̇ = (Aζ + e₂ρ)/|ζ₁| with A = [[−k₁/2, 1/2], [−k₂, 0]] and ρ = |ζ₁|Ḋ, |ρ| ≤ L|ζ₁|.
    const double a11 = -0.5 * k1, a12 = 0.5, a21 = -k2;
    const double pa11 = c.p11 * a11 + c.p12 * a21, pa12 = c.p11 * a12;
    const double pa21 = c.p12 * a11 + c.p22 * a21, pa22 = c.p12 * a12;
    const double m11 = 2.0 * pa11, m12 = pa12 + pa21, m22 = 2.0 * pa22;  // AᵀP + PA
    // |V̇||ζ₁| ≤ ζᵀMζ + 2L|ζ₁||bᵀζ| with b = (p12, p22); as |x| = max(x, −x), the worst case
    // is the larger of the two quadratic forms M ± L(e₁bᵀ + beᵀ₁), and the minimum over the
    // unit circle of −(that) is the smaller of their negated forms' least eigenvalues.
    double w = std::numeric_limits<double>::infinity();
    for (double sigma : {1.0, -1.0}) {
        const double n11 = -(m11 + sigma * L * 2.0 * c.p12);
        const double n12 = -(m12 + sigma * L * c.p22);
        const double n22 = -m22;
        w = std::fmin(w, minEigen(n11, n12, n22));
    }
    c.wMin = w;
    const double lmax =
        0.5 * (c.p11 + c.p22) + std::sqrt(0.25 * (c.p11 - c.p22) * (c.p11 - c.p22) + c.p12 * c.p12);
    // V̇ ≤ −wMin ‖ζ‖²/|ζ₁| ≤ −wMin ‖ζ‖ ≤ −(wMin/√λmax) V^½.
    c.gamma = w / std::sqrt(lmax);
    return c;
}

}  // namespace sa
