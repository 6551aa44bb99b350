#pragma once
/// @file SliderScale.h
/// Where a slider's handle sits for a value of a parameter, and back: a linear scale for a
/// range of about the default's size, a logarithmic one for a range that spans decades
/// (disturbance scale 0–1000 around 1, φ 0–2 around 0.01), so the default never sits at an
/// end. Pure functions of the table row, without Qt.

#include "params/Param.h"

namespace sa::ui {

/// The mapping between the positions 0 … steps of a slider and the values of one field.
class SliderScale {
  public:
    /// The scale for a field of this range and default, over positions 0 … steps; with
    /// decimals ≥ 0 its ends are admissible values of that many decimals (a spin box that
    /// shows [−π, π] with 3 decimals holds −3.141 … 3.141, not the refused −3.142).
    static SliderScale forField(const ParamInfo& info, double defaultValue, int steps,
                                int decimals = -1);

    /// The value at position pos (clamped to 0 … steps): a whole number for a whole-number
    /// field, inside the range otherwise (an open end is not reached).
    [[nodiscard]] double valueAt(int pos) const;
    /// The position nearest to v; values outside the span go to its ends.
    [[nodiscard]] int positionOf(double v) const;

    [[nodiscard]] int steps() const { return steps_; }
    [[nodiscard]] bool logarithmic() const { return offset_ >= 0.0; }
    /// The values at position 0 and at position steps().
    [[nodiscard]] double low() const { return lo_; }
    [[nodiscard]] double high() const { return hi_; }

  private:
    double lo_ = 0.0, hi_ = 1.0;
    // Logarithmic when ≥ 0: v − lo + offset runs geometrically from offset to hi − lo + offset.
    double offset_ = -1.0;
    int steps_ = 1;
    bool integer_ = false;
};

}  // namespace sa::ui
