#include "sim/Disturbance.h"

#include <array>
#include <cmath>

#include "math/SinCos.h"

namespace sa {

std::span<const Field<DisturbanceParams>> DisturbanceParams::fields() {
    static const std::array<Field<DisturbanceParams>, 2> table{{
        field<&DisturbanceParams::amplitude>({.name = "amplitude",
                                              .symbol = "A",
                                              .label = "scale",
                                              .range = {.min = 0.0, .max = 1000.0},
                                              .doc = "scale of Γ_ext = A (0.2 sin ωt + 0.1 sin "
                                                     "2ωt); 1 is the paper's, 0 turns it off"}),
        field<&DisturbanceParams::frequency>(
            {.name = "frequency",
             .symbol = "ω",
             .label = "frequency",
             .unit = "rad/s",
             .range = {.min = 0.0, .max = 1000.0},
             .doc = "angular frequency of Γ_ext; 1 is the paper's"}),
    }};
    return table;
}

Vec2 disturbance(const DisturbanceParams& p, double t) {
    // Section V: Γ_ext(t) = 0.2 sin t + 0.1 sin 2t on each joint.
    // 0.1 sin 2ωt = 0.2 sin ωt cos ωt: one sincos instead of two sines.
    const double wt = p.frequency * t;
    const SinCos sc = SinCos::of(wt);
    const double d = p.amplitude * 0.2 * sc.s * (1.0 + sc.c);
    return {d, d};
}

}  // namespace sa
