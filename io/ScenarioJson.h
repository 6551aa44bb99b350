#pragma once
/// @file ScenarioJson.h
/// A scenario's sections written into a JsonWriter, for scenario files and metrics.json.

#include "io/JsonWriter.h"
#include "sim/Scenario.h"

namespace sa::io {

/// Writes every section as "name": {fields...}, choices first, then the table's fields,
/// into the object that is open in w.
void writeSections(JsonWriter& w, const Scenario& s);

/// As writeSections, only the sections of ControlParams in `only` (in file order).
void writeSections(JsonWriter& w, const Scenario& s, ControlSections only);

}  // namespace sa::io
