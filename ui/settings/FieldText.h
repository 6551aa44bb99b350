#pragma once
/// @file FieldText.h
/// The words of the settings panel: a field's label and tooltip from its table row, and
/// where each section goes and when it shows.

#include <QString>
#include <string>
#include <string_view>

#include "control/ControllerRegistry.h"

namespace sa::ui {

/// "<i>φ</i>&nbsp;boundary layer": the paper's symbol (k_p with a subscript) and the short
/// name (the key where there is none), with ⟲ for a field that applies at the next reset.
QString labelText(std::string_view symbol, std::string_view label, std::string_view name,
                  bool needsReset);
/// The tooltip: title, unit, meaning, range (when given) and the reset rule.
QString tipText(std::string_view title, std::string_view unit, std::string_view doc,
                const std::string& range, bool needsReset);
/// True when the section shows for the law: its gain sections while it runs, the fuzzy
/// model's while it runs on that model, every other section always.
/// `control` is the section's bit of ControlParams (empty outside ControlParams).
bool relevant(const ControllerEntry& law, ControlSections control, bool fuzzyModelSection);
/// Where a section goes: 0 the law, 1 its gains, 2 the disturbance, 3 the uncertainty,
/// 4 the rest (folded at first).
int rank(std::string_view section, ControlSections control);

}  // namespace sa::ui
