#pragma once
/// @file ArmParams.h
/// Physical parameters of the two-link arm of the paper's section V.

#include <span>
#include <string_view>

#include "params/Param.h"

namespace sa {

/// Point masses at the link tips (paper, Fig. 3); defaults are the paper's values.
struct ArmParams {
    double m1 = 1.0;  ///< kg, mass at the tip of link 1
    double m2 = 1.0;  ///< kg, mass at the tip of link 2
    double l1 = 1.0;  ///< m, length of link 1
    double l2 = 1.0;  ///< m, length of link 2
    double g = 9.8;   ///< m/s², gravity

    static std::span<const Field<ArmParams>> fields();
    static std::span<const ChoiceField<ArmParams>> choices() { return {}; }
    void check(std::string_view) const {}

    bool operator==(const ArmParams&) const = default;
};

/// How the plant's parameters differ from the controller's nominal ones (eq. 5).
struct UncertaintyParams {
    double percent = 10.0;      ///< plant = nominal × (1 + percent/100)
    bool scaleLengths = false;  ///< also scale l1, l2 (masses are always scaled)

    static std::span<const Field<UncertaintyParams>> fields();
    static std::span<const ChoiceField<UncertaintyParams>> choices() { return {}; }
    void check(std::string_view) const {}

    bool operator==(const UncertaintyParams&) const = default;
};

/// The plant's true parameters: the nominal ones perturbed by the uncertainty.
/// Scaling both masses by 1+p gives exactly ΔM = p M0, ΔC = p C0, ΔG = p G0 (docs/model.md §1).
ArmParams perturbed(const ArmParams& nominal, const UncertaintyParams& u);

}  // namespace sa
