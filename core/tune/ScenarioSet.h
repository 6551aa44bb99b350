#pragma once
/// @file ScenarioSet.h
/// A set of scenarios made from one by changing a few fields: what a tuning trains on
/// and is validated on.
///
/// Syntax: GROUP[+GROUP...], a GROUP being FACTOR[;FACTOR...] and a FACTOR
/// FIELD=V[,V...] with FIELD a numeric scenario path. A group is the product of its
/// factors (last factor fastest); the set is its groups one after the other. So
/// "uncertainty.percent=-10,0,10+disturbance.amplitude=0.5,1,2" is six scenarios (three
/// uncertainties at the scenario's amplitude, then three amplitudes at its uncertainty),
/// and "uncertainty.percent=-10,10;disturbance.amplitude=0.5,2" four.

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "control/ControllerRegistry.h"
#include "sim/FieldPath.h"

namespace sa {

/// One scenario of a set: the fields changed and their values.
struct SetPoint {
    std::vector<std::pair<ScenarioField, double>> changes;
    /// "uncertainty.percent=-10 disturbance.amplitude=1", for tables.
    [[nodiscard]] std::string label() const;
    /// base with the changes.
    [[nodiscard]] Scenario applied(const Scenario& base) const;
};

/// The tuner's training set when none is given (six scenarios).
inline constexpr std::string_view kDefaultTrainingSet =
    "uncertainty.percent=-10,0,10+disturbance.amplitude=0.5,1,2";
/// The validation set when none is given: other uncertainties and other initial
/// states, none of them a training point (six scenarios).
inline constexpr std::string_view kDefaultValidationSet =
    "uncertainty.percent=-20,20+initial.q1=-0.3,0.6;initial.q2=0.3,1.2";

/// Parses a set; nullopt and *error naming the part that is wrong (an unknown or a
/// non-numeric field, a value that is no number, an empty part, over 10,000 points).
std::optional<std::vector<SetPoint>> parseScenarioSet(std::string_view text, std::string* error);

/// The scenarios of the set `text` made from base, to tune the laws `kinds` on; nullopt and
/// *error when the set does not parse, when it changes a gain the tuning searches for one
/// of the laws (every point of the search sets it, so the set's value would go unused), or
/// when one of its scenarios is refused ("LABEL is refused: why"). points, when given, gets
/// the set's points.
std::optional<std::vector<Scenario>> readScenarioSet(std::string_view text, const Scenario& base,
                                                     std::span<const ControllerKind> kinds,
                                                     std::string* error,
                                                     std::vector<SetPoint>* points = nullptr);

}  // namespace sa
