#pragma once
/// @file RunReport.h
/// How a finished run is reported in words, the same in metrics.json, comparison.csv, the
/// command line's summary and the Python module.

#include <string>

#include "run/Runner.h"

namespace sa {

/// "finished", "diverged", "partial" (stopped by a signal before its end), "stopped" (at one
/// of its RunLimits) or "running".
[[nodiscard]] const char* statusName(const RunResult& r);

/// Why the run lacks a figure: its late-error and settling notes, joined ("" when none).
[[nodiscard]] std::string runNote(const RunResult& r);

}  // namespace sa
