#include "dynamics/ArmParams.h"

#include <array>

namespace sa {

std::span<const Field<ArmParams>> ArmParams::fields() {
    static const std::array<Field<ArmParams>, 5> table{{
        field<&ArmParams::m1>({.name = "m1",
                               .symbol = "m₁",
                               .label = "link 1 mass",
                               .unit = "kg",
                               .range = {.min = 0.0, .max = 100.0, .minOpen = true},
                               .doc = "mass at the tip of link 1 (section V)"}),
        field<&ArmParams::m2>({.name = "m2",
                               .symbol = "m₂",
                               .label = "link 2 mass",
                               .unit = "kg",
                               .range = {.min = 0.0, .max = 100.0, .minOpen = true},
                               .doc = "mass at the tip of link 2 (section V)"}),
        field<&ArmParams::l1>({.name = "l1",
                               .symbol = "l₁",
                               .label = "link 1 length",
                               .unit = "m",
                               .range = {.min = 0.0, .max = 10.0, .minOpen = true},
                               .doc = "length of link 1 (section V)"}),
        field<&ArmParams::l2>({.name = "l2",
                               .symbol = "l₂",
                               .label = "link 2 length",
                               .unit = "m",
                               .range = {.min = 0.0, .max = 10.0, .minOpen = true},
                               .doc = "length of link 2 (section V)"}),
        field<&ArmParams::g>({.name = "g",
                              .symbol = "g",
                              .label = "gravity",
                              .unit = "m/s²",
                              .range = {.min = 0.0, .max = 100.0},
                              .doc = "gravitational acceleration"}),
    }};
    return table;
}

std::span<const Field<UncertaintyParams>> UncertaintyParams::fields() {
    static const std::array<Field<UncertaintyParams>, 2> table{{
        field<&UncertaintyParams::percent>(
            {.name = "percent",
             .symbol = "Δ",
             .label = "parameter error",
             .unit = "%",
             .range = {.min = -50.0, .max = 100.0},
             .doc = "plant parameters = nominal × (1 + Δ/100); the paper uses 10 (eq. 5)"}),
        field<&UncertaintyParams::scaleLengths>(
            {.name = "scaleLengths",
             .label = "lengths too",
             .range = {.min = 0.0, .max = 1.0},
             .doc = "scale the link lengths too, not only the masses"}),
    }};
    return table;
}

ArmParams perturbed(const ArmParams& nominal, const UncertaintyParams& u) {
    const double k = 1.0 + u.percent / 100.0;
    ArmParams p = nominal;
    p.m1 *= k;
    p.m2 *= k;
    if (u.scaleLengths) {
        p.l1 *= k;
        p.l2 *= k;
    }
    return p;
}

}  // namespace sa
