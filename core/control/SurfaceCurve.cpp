#include "control/SurfaceCurve.h"

namespace sa {

bool surfaceRateAt(const ControllerEntry& law, const ControlParams& p, double e, double limit,
                   double& de) {
    if (!law.surface) return false;
    double lo = -limit, hi = limit;
    const double slo = law.surface(p, e, lo), shi = law.surface(p, e, hi);
    if (!(slo <= 0.0 && shi >= 0.0)) return false;
    // 80 halvings take any double interval down to adjacent values.
    for (int i = 0; i < 80 && hi - lo > 0.0; ++i) {
        const double mid = 0.5 * (lo + hi);
        if (mid == lo || mid == hi) break;
        (law.surface(p, e, mid) < 0.0 ? lo : hi) = mid;
    }
    de = 0.5 * (lo + hi);
    return true;
}

std::vector<std::pair<double, double>> surfaceCurve(const ControllerEntry& law,
                                                    const ControlParams& p, double e0, double e1,
                                                    int n, double limit) {
    std::vector<std::pair<double, double>> curve;
    if (!law.surface || n < 2) return curve;
    curve.reserve(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        const double e = e0 + (e1 - e0) * i / (n - 1);
        double de = 0.0;
        if (surfaceRateAt(law, p, e, limit, de)) curve.emplace_back(e, de);
    }
    return curve;
}

}  // namespace sa
