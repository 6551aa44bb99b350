#pragma once
/// @file SweepCsv.h
/// sweep.csv: one row per run and joint, in long form: the run and point index, the
/// varied values, the controller, the status and every metric the core computes.

#include <string>
#include <vector>

#include "run/Sweep.h"

namespace sa::io {

/// The header row (with newline) for the varied fields' paths.
std::string sweepCsvHeader(const std::vector<std::string>& variedPaths);

/// Appends the two rows (joints 1 and 2) of one run, numbers in shortest round-trip
/// form. Status: finished, diverged (with the time of divergence), or refused (a
/// cross-field rule the point broke; the metrics are empty).
void appendSweepRows(std::string& out, const SweepRun& r);

}  // namespace sa::io
