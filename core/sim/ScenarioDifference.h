#pragma once
/// @file ScenarioDifference.h
/// A run's name that says how its settings differ from a base scenario's.

#include <string>

#include "sim/Scenario.h"

namespace sa {

/// The run's controller, then each setting that differs from base and has an effect on that
/// controller, in the order of the files with the controller's own sections first:
/// "smc", "nftsmc-t2, k01 = 10", "fsmc, uncertainty.percent = 20", "smc, switching = sign".
/// A gain is named by its own name (it is unique among the sections the law reads), any
/// other field as "section.name"; numbers are written in their shortest exact form, flags as
/// on / off. Sections the law does not read (another law's gains, the fuzzy model of a law
/// on the exact model) and fields that have no effect (ControllerChoice::uses and the like)
/// are left out.
std::string describeDifference(const Scenario& base, const Scenario& run);

/// How a name spells a setting: Keys as above, for files and logs; Symbols for people, a
/// field by its table's symbol (else its label) with its unit and numbers to four
/// significant digits, minus as "−": "nftsmc-t2, Δ = −30 %", "smc, φ = 0.005472 rad".
enum class Wording { Keys, Symbols };
std::string describeDifference(const Scenario& base, const Scenario& run, Wording wording);

/// What changed from before to after, in the same words without the controller's name
/// unless the law itself changed: "k01 = 10", "switching = sign, disturbance.amplitude = 2",
/// "controller = fsmc". Empty when nothing that acts on after's law changed.
std::string describeChange(const Scenario& before, const Scenario& after,
                           Wording wording = Wording::Keys);

}  // namespace sa
