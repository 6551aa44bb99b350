#pragma once
/// @file PyRun.h
/// One run for Python: the recorded samples kept in one buffer that NumPy views without a
/// copy, and the run's report.

#include <vector>

#include "run/Runner.h"

namespace sa::py {

/// What `slidingarm.run` returns before the package shapes it.
struct RunOutput {
    RunResult result;
    std::vector<Sample> samples;  ///< one per control step, as trajectory.csv's rows
};

/// Runs s (validated) on the core's `simulate`, as `slidingarm run` does, without the GIL.
RunOutput runScenario(const Scenario& s);

}  // namespace sa::py
