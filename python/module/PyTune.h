#pragma once
/// @file PyTune.h
/// A tuning for Python: the settings checked by the rules `slidingarm tune` applies and
/// each law tuned by the core's tune() on the same training scenarios.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "tune/ScenarioSet.h"
#include "tune/Tuner.h"

namespace sa::py {

/// What `slidingarm.tune` asks for, as the options of `slidingarm tune` spell it.
struct TuneRequest {
    std::vector<std::string> controllers;
    std::string train{kDefaultTrainingSet};  ///< a scenario set, as --train
    std::string budget;                      ///< "maxTorque<=25,...", as --budget
    std::string objective = "rms";
    std::string aggregate = "mean";
    std::size_t evaluations = 2000;
    std::uint64_t seed = 1;
    std::size_t jobs = 0;
};

/// The settings of q; throws std::invalid_argument with the option's reason.
TuneSettings tuneSettings(const TuneRequest& q);

/// Every law of q tuned on the training set of q made from base, in q's order. Throws
/// std::invalid_argument when the request may not run. A law registered from Python runs
/// its training scenarios on this thread alone, which holds the GIL then; call without the
/// GIL otherwise.
std::vector<TuneResult> tuneLaws(const Scenario& base, const TuneRequest& q);

}  // namespace sa::py
