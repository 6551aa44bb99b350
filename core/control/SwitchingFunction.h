#pragma once
/// @file SwitchingFunction.h
/// The discontinuity of the reaching law and its smooth replacements (docs/model.md §4).

#include <string_view>

#include "params/EnumNames.h"

namespace sa {

enum class SwitchingKind {
    Sign,        ///< sign(S): the paper's choice; chatters
    Saturation,  ///< sat(S/φ): linear inside the boundary layer |S| < φ
    Tanh,        ///< tanh(S/φ)
    Fuzzy,       ///< fuzzySwitching(S/φ): three-rule type-1 fuzzy function (Hamzaoui et al. 2004)
};

/// The names of the switching functions in scenario files and on the command line.
inline constexpr auto kSwitchingNames = enumNames<SwitchingKind>({
    {SwitchingKind::Sign, "sign", "Sign sign(S)"},
    {SwitchingKind::Saturation, "sat", "Saturation sat(S/φ)"},
    {SwitchingKind::Tanh, "tanh", "Hyperbolic tangent tanh(S/φ)"},
    {SwitchingKind::Fuzzy, "fuzzy", "Fuzzy, three rules"},
});

std::string_view toString(SwitchingKind k);
/// Parses a name of kSwitchingNames; returns false otherwise.
bool parseSwitching(std::string_view s, SwitchingKind& out);

/// The type-1 fuzzy switching function of x = s/φ (docs/model.md §4): rules N → −1,
/// Z → 0, P → +1; triangular input sets N, Z, P peaked at −1, 0, +1 (N and P shouldered
/// beyond ±1), output triangles of half-width 1 at −1, 0, +1, min implication, max
/// aggregation and centre-of-gravity defuzzification. Odd, monotone, equal to ±1 for
/// |x| ≥ 1; unlike sat(x) it is not linear inside the layer. Computed exactly.
double fuzzySwitching(double x);

/// The switching function applied to one sliding variable s, with boundary layer phi > 0.
double switching(SwitchingKind kind, double s, double phi);

}  // namespace sa
