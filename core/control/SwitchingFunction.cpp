#include "control/SwitchingFunction.h"

#include <algorithm>
#include <cmath>

#include "math/Clamp.h"

namespace sa {

double fuzzySwitching(double x) {
    if (std::isnan(x)) return 0.0;
    // The rule base is symmetric: compute for |x| and restore the sign.
    const double a = std::min(std::abs(x), 1.0);  // P is shouldered: nothing changes beyond 1
    // Only Z (firing 1 − a) and P (firing a) fire; the aggregated set is the larger of the
    // output triangles Z on [−1, 1] and P on [0, 2], each clipped at its rule's firing.
    // It is linear between its kinks (feet, peaks, clip corners, crossings of the sides),
    // and integrating it piece by piece gives, for every a in [0, 1] (either order of the
    // kinks, a ≶ ½), the area 1 + a − a² (≥ 1, never 0) and the first moment a(3 − a)/2:
    // the centroid is their quotient.
    const double y = a * (3.0 - a) / (2.0 * (1.0 + a - a * a));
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
        // Written without branches: near the surface (with a noisy sensor, at every other
        // step) S changes its sign or leaves ±φ unpredictably, and a mispredicted branch
        // costs more than these few instructions.
        case SwitchingKind::Sign:
            // sign(0) = 0: on the surface the reaching law pushes nowhere (NaN gives 0 too).
            return static_cast<double>(static_cast<int>(s > 0.0) - static_cast<int>(s < 0.0));
        case SwitchingKind::Saturation:
            return clampNoBranch(s / phi, -1.0, 1.0);
        case SwitchingKind::Tanh:
            return std::tanh(s / phi);
        case SwitchingKind::Fuzzy:
            return fuzzySwitching(s / phi);
    }
    return 0.0;
}

}  // namespace sa
