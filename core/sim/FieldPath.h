#pragma once
/// @file FieldPath.h
/// A numeric field of a scenario named by its path, "section.name" as in the files
/// ("uncertainty.percent", "disturbance.amplitude"): what sweeps and tuners vary.

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "params/Param.h"
#include "sim/Scenario.h"

namespace sa {

/// One numeric field, with its table row and how to read and write it in a Scenario.
struct ScenarioField {
    std::string path;  ///< "section.name"
    ParamInfo info;
    bool flag = false;  ///< a yes/no switch
    std::function<double(const Scenario&)> get;
    /// Stores v without checking it; validate() checks.
    std::function<void(Scenario&, double)> set;
};

/// What findScenarioField found for a path.
enum class FieldLookup { Numeric, Choice, Unknown };

/// The numeric field at path (a gain of a law registered at run time too, "law.gain",
/// ExternalLaws.h); nullopt when there is none, with *kind saying whether
/// the path names a choice (an enum, not a number) or nothing at all.
std::optional<ScenarioField> findScenarioField(std::string_view path, FieldLookup* kind = nullptr);

/// The field of the gain g (a registry's tunable), found by its member; nullopt when no
/// table row reads that member.
std::optional<ScenarioField> scenarioField(const ControlGain& g);

/// Every numeric field's path, in file order (for messages and help).
std::vector<std::string> scenarioFieldPaths();

}  // namespace sa
