#include "control/SwitchingFunction.h"

#include <cmath>

namespace sa {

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
    }
    return 0.0;
}

}  // namespace sa
