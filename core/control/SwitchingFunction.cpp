#include "control/SwitchingFunction.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace sa {

namespace {

/// The aggregated output set at y for input 0 ≤ x ≤ 1: only Z (firing 1 − x) and
/// P (firing x) fire, each output triangle clipped at its rule's firing.
double aggregated(double x, double y) {
    const double z = std::min(std::max(0.0, 1.0 - std::abs(y)), 1.0 - x);
    const double p = std::min(std::max(0.0, 1.0 - std::abs(y - 1.0)), x);
    return std::max(z, p);
}

}  // namespace

double fuzzySwitching(double x) {
    if (std::isnan(x)) return 0.0;
    // The rule base is symmetric: compute for |x| and restore the sign.
    const double a = std::min(std::abs(x), 1.0);  // P is shouldered: nothing changes beyond 1
    // Every kink of the aggregated set: feet, peaks, clip corners and crossings of the
    // sides. Between consecutive kinks the set is linear, so the integrals below are exact.
    std::array<double, 10> kink{-1.0, -a, 0.0, a, 0.5, 1.0 - a, 1.0, 1.0 + a, 2.0 - a, 2.0};
    std::sort(kink.begin(), kink.end());
    double area = 0.0, moment = 0.0;
    for (std::size_t i = 0; i + 1 < kink.size(); ++i) {
        const double y0 = kink[i], y1 = kink[i + 1], h = y1 - y0;
        if (h <= 0.0) continue;
        const double m0 = aggregated(a, y0), m1 = aggregated(a, y1);
        area += 0.5 * h * (m0 + m1);
        // ∫ y μ(y) dy of a linear μ on [y0, y1]
        moment += h / 6.0 * (2.0 * y0 * m0 + y0 * m1 + y1 * m0 + 2.0 * y1 * m1);
    }
    const double y = moment / area;  // area ≥ 1/2 for every a in [0, 1]: never 0
    return x < 0.0 ? -y : y;
}

std::string_view toString(SwitchingKind k) {
    return kSwitchingNames.nameOf(k);
}

bool parseSwitching(std::string_view s, SwitchingKind& out) {
    return kSwitchingNames.parse(s, out);
}

double switching(SwitchingKind kind, double s, double phi) {
    switch (kind) {
        case SwitchingKind::Sign:
            // sign(0) = 0: on the surface the reaching law pushes nowhere.
            return s > 0.0 ? 1.0 : (s < 0.0 ? -1.0 : 0.0);
        case SwitchingKind::Saturation: {
            const double x = s / phi;
            return x > 1.0 ? 1.0 : (x < -1.0 ? -1.0 : x);
        }
        case SwitchingKind::Tanh:
            return std::tanh(s / phi);
        case SwitchingKind::Fuzzy:
            return fuzzySwitching(s / phi);
    }
    return 0.0;
}

}  // namespace sa
