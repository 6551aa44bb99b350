#pragma once
/// @file ScenarioSchema.h
/// The JSON Schema (draft 2020-12) of scenario files, generated from the parameter
/// tables; resources/scenario.schema.json is this output, checked by a test.

#include <QByteArray>

namespace sa::io {

/// The schema document, with every field's range, unit, meaning and default.
QByteArray scenarioSchema();

}  // namespace sa::io
