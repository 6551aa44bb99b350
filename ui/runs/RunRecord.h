#pragma once
/// @file RunRecord.h
/// The window's runs as an export's provenance (io/ExportRecord.h).

#include <string>

#include "io/ExportRecord.h"

namespace sa::ui {

class RunList;
struct RunView;

/// The runs an export shows: every visible run (all of them when there is only one, or
/// with `all`), each with the settings it ran (RunView::applied), for the range [t0, t1].
io::ExportRecord recordRuns(const RunList& runs, std::string what, double t0, double t1,
                            bool all = false);

/// One run alone (the selected run's CSV).
io::ExportRecord recordRun(const RunView& run, std::string what);

/// The runs an export shows, by the rule of recordRuns.
bool exported(const RunList& runs, const RunView& r);

}  // namespace sa::ui
