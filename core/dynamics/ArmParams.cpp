#include "dynamics/ArmParams.h"

#include <array>

namespace sa {

std::span<const Field<ArmParams>> ArmParams::fields() {
    static const std::array<Field<ArmParams>, 5> table{{
        field<&ArmParams::m1>(
            {"m1", "m₁", "kg", {0.0, 100.0, true, false}, "mass at the tip of link 1 (section V)"}),
        field<&ArmParams::m2>(
            {"m2", "m₂", "kg", {0.0, 100.0, true, false}, "mass at the tip of link 2 (section V)"}),
        field<&ArmParams::l1>(
            {"l1", "l₁", "m", {0.0, 10.0, true, false}, "length of link 1 (section V)"}),
        field<&ArmParams::l2>(
            {"l2", "l₂", "m", {0.0, 10.0, true, false}, "length of link 2 (section V)"}),
        field<&ArmParams::g>(
            {"g", "g", "m/s²", {0.0, 100.0, false, false}, "gravitational acceleration"}),
    }};
    return table;
}

std::span<const Field<UncertaintyParams>> UncertaintyParams::fields() {
    static const std::array<Field<UncertaintyParams>, 2> table{{
        field<&UncertaintyParams::percent>(
            {"percent",
             "Δ",
             "%",
             {-50.0, 100.0},
             "plant parameters = nominal × (1 + Δ/100); the paper uses 10 (eq. 5)"}),
        field<&UncertaintyParams::scaleLengths>(
            {"scaleLengths",
             "",
             "",
             {0.0, 1.0},
             "scale the link lengths too, not only the masses"}),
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
