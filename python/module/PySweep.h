#pragma once
/// @file PySweep.h
/// A robustness map for Python: the plan checked by the rules `slidingarm sweep` applies,
/// run by the core's runSweep and written as sweep.csv's text by the same writer.

#include <cstddef>
#include <cstdint>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "sim/Scenario.h"

namespace sa::py {

/// What `slidingarm.sweep` asks for: grid axes (FIELD, FROM, TO, N) or Monte Carlo draws
/// with spreads (FIELD, X), the laws by name and the threads.
struct SweepRequest {
    std::vector<std::tuple<std::string, double, double, std::size_t>> grid;
    std::size_t draws = 0;
    std::uint64_t seed = 1;
    std::vector<std::pair<std::string, double>> spreads;
    std::vector<std::string> controllers;
    std::size_t jobs = 0;
};

/// The sweep of base under q, as the text of sweep.csv (header and rows). Throws
/// std::invalid_argument with the reason when the plan may not run. A plan with a law
/// registered from Python runs on this thread alone, which holds the GIL then; call
/// without the GIL otherwise.
std::string sweepCsvText(const Scenario& base, const SweepRequest& q);

}  // namespace sa::py
