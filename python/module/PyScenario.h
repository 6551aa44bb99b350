#pragma once
/// @file PyScenario.h
/// Scenarios for Python: a preset, a file or the text of a dict, read by the same reader
/// and tables as a scenario file, so a bad value fails with the file reader's message.

#include <string>

#include "sim/Scenario.h"

namespace sa::py {

/// The scenario of a preset (":paper-sine") or a file path, as scenario JSON text.
std::string scenarioJson(const std::string& spec);

/// The scenario in JSON text (a dict Python wrote), validated; `origin` names it in a
/// message. Throws std::invalid_argument with the reader's one-line message.
Scenario readScenario(const std::string& json, const std::string& origin);

}  // namespace sa::py
