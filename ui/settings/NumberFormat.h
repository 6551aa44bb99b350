#pragma once
/// @file NumberFormat.h
/// How a field's number is shown and stepped in its spin box: decimals and a step that fit
/// the size of its default (or of its range, for a default of 0). Pure, without Qt.

#include "params/Param.h"

namespace sa::ui {

/// Decimals that show the default with three significant digits (0 for a whole number,
/// at most 6).
int decimalsFor(const ParamInfo& info, double defaultValue);
/// The admissible values that a number of so many decimals can hold: the range's ends
/// rounded inwards, one unit in from an open end ((0, 2] with 4 decimals: [0.0001, 2]).
Range shownRange(const ParamInfo& info, int decimals);
/// One unit of the second-last shown digit of the default (1 for a whole number).
double stepFor(const ParamInfo& info, double defaultValue);

}  // namespace sa::ui
