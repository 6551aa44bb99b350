#pragma once
/// @file ScenarioJson.h
/// A scenario's sections written into a JsonWriter, for scenario files and metrics.json.

#include <span>
#include <string_view>

#include "io/JsonWriter.h"
#include "sim/Scenario.h"

namespace sa::io {

/// Writes every section as "name": {fields...}, choices first, then the table's fields,
/// into the object that is open in w.
void writeSections(JsonWriter& w, const Scenario& s);

/// As writeSections, only the sections named in `only` (in file order).
void writeSections(JsonWriter& w, const Scenario& s, std::span<const std::string_view> only);

}  // namespace sa::io
