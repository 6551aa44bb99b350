#pragma once
/// @file SearchBox.h
/// The gains a tuning searches for one law (the registry's tunable list) and the box
/// each lives in, mapped to [0, 1] so that one optimiser sees every law alike.

#include <string>
#include <vector>

#include "control/ControllerRegistry.h"
#include "sim/FieldPath.h"

namespace sa {

/// One searched gain: its scenario field and its interval [lo, hi].
///
/// The box follows the parameter table's range. A range narrower than two decades
/// with a positive lower end (α, β, p/q), or one inside (0, 1] (γ), is searched
/// linearly over the whole range. Any other range reaches down to 0 or spans many
/// decades (k₀₁ in (0, 1000], γ_f in [0, 10⁶]), which no finite logarithmic box holds:
/// it is searched on a logarithmic scale over three decades either side of the
/// project's hand-tuned value (the parameter struct's default), clipped to the range.
/// Open ends are kept out by a relative 10⁻⁹.
struct TunedGain {
    ScenarioField field;
    double lo = 0.0, hi = 0.0;
    bool logarithmic = false;

    /// The gain at u in [0, 1] (u = 0 gives lo, u = 1 gives hi).
    [[nodiscard]] double at(double u) const;
    /// The u in [0, 1] of gain x, clamped into the box.
    [[nodiscard]] double unitOf(double x) const;
};

/// The searched gains of law k, in the registry's order.
[[nodiscard]] std::vector<TunedGain> searchBox(ControllerKind k);

/// Writes gains (one value per entry of box, in its order) into s.
void applyGains(Scenario& s, const std::vector<TunedGain>& box, const std::vector<double>& gains);

}  // namespace sa
