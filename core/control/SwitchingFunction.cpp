#include "control/SwitchingFunction.h"

#include <array>
#include <cmath>

namespace sa {

namespace {
constexpr std::array<SwitchingKind, 3> kKinds{SwitchingKind::Sign, SwitchingKind::Saturation,
                                              SwitchingKind::Tanh};
constexpr std::array<std::string_view, 3> kNames{"sign", "sat", "tanh"};
}  // namespace

std::string_view toString(SwitchingKind k) {
    for (std::size_t i = 0; i < kKinds.size(); ++i)
        if (kKinds[i] == k) return kNames[i];
    return "?";
}

bool parseSwitching(std::string_view s, SwitchingKind& out) {
    for (std::size_t i = 0; i < kKinds.size(); ++i) {
        if (kNames[i] == s) {
            out = kKinds[i];
            return true;
        }
    }
    return false;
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
