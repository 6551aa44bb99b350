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
};

/// The names of the switching functions in scenario files and on the command line.
inline constexpr auto kSwitchingNames = enumNames<SwitchingKind>({
    {SwitchingKind::Sign, "sign", "Sign sign(S)"},
    {SwitchingKind::Saturation, "sat", "Saturation sat(S/φ)"},
    {SwitchingKind::Tanh, "tanh", "Hyperbolic tangent tanh(S/φ)"},
});

std::string_view toString(SwitchingKind k);
/// Parses a name of kSwitchingNames; returns false otherwise.
bool parseSwitching(std::string_view s, SwitchingKind& out);

/// The switching function applied to one sliding variable s, with boundary layer phi > 0.
double switching(SwitchingKind kind, double s, double phi);

}  // namespace sa
