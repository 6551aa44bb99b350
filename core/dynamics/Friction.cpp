#include "dynamics/Friction.h"

#include <array>

namespace sa {

std::span<const Field<FrictionParams>> FrictionParams::fields() {
    static const std::array<Field<FrictionParams>, 3> table{{
        field<&FrictionParams::viscous>(
            {.name = "viscous",
             .symbol = "b",
             .label = "viscous friction",
             .unit = "N·m·s/rad",
             .range = {.min = 0.0, .max = 1000.0},
             .doc = "viscous friction −b ω at each joint (ω its own rate: q̇₁, q̇₂ − q̇₁)"}),
        field<&FrictionParams::coulomb>({.name = "coulomb",
                                         .symbol = "c",
                                         .label = "Coulomb friction",
                                         .unit = "N·m",
                                         .range = {.min = 0.0, .max = 1000.0},
                                         .doc = "Coulomb friction −c sat(ω/v₀) at each joint: −c "
                                                "sign ω above v₀, a damper of c/v₀ below"}),
        field<&FrictionParams::smoothing>(
            {.name = "smoothing",
             .symbol = "v₀",
             .label = "Coulomb smoothing",
             .unit = "rad/s",
             .range = {.min = 1.0e-6, .max = 10.0},
             .doc = "rate below which the Coulomb term turns into a damper of c/v₀ (a stiff "
                    "damper needs a small step: h c/(v₀ I) < 2 on Bullet)"}),
    }};
    return table;
}

}  // namespace sa
