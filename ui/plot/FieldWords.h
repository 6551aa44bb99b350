#pragma once
/// @file FieldWords.h
/// Scenario fields and sets of scenarios in a person's words: the parameter tables'
/// symbols, labels and units where files and options spell keys.

#include <QString>
#include <string_view>

namespace sa::ui {

/// A field by its table's symbol, label and unit, "Δ parameter error [%]"; the path
/// itself for a field no table has.
QString fieldWords(std::string_view path);

/// A set of scenarios (ScenarioSet.h's syntax) in words: "6 scenarios: Δ parameter
/// error [%] = −10, 0, 10, then A scale = 0.5, 1, 2" for
/// "uncertainty.percent=-10,0,10+disturbance.amplitude=0.5,1,2", a group's factors joined
/// by " × "; empty for a set that does not parse.
QString scenarioSetWords(std::string_view text);

}  // namespace sa::ui
