#pragma once
/// @file LiveSettings.h
/// Which of a run's new settings act at once and which wait for its next reset.

#include "sim/FieldPath.h"
#include "sim/Scenario.h"

namespace sa {

/// The settings a run steps with after `posted` reaches it while it runs with `running`:
/// posted, less every field whose table marks it needsReset (kept from running), less the
/// plant and the initial state (built only at a reset). Simulation::setScenario takes
/// exactly these.
[[nodiscard]] Scenario liveSettings(const Scenario& running, const Scenario& posted);

/// liveSettings in place: `running` takes the settings of `posted` that act at once,
/// section by section, without a copy of the whole scenario.
void takeLiveSettings(Scenario& running, const Scenario& posted);

/// Whether a new value of the field reaches a run while it runs (liveSettings keeps
/// it); false for what acts only from a run's start: a needsReset field, the plant's,
/// the initial state's.
[[nodiscard]] bool actsLive(const ScenarioField& field);

}  // namespace sa
