#pragma once
/// @file SweepReport.h
/// What `sweep` makes of a finished sweep.csv: the fraction of runs per controller
/// that meet a --spec, with its 95 % Clopper–Pearson interval (spec.csv, spec.md), and
/// the figures (--plots). Read back from the file, so a fresh, a resumed, a merged
/// sweep and `sweep --report DIR` all give the same report.

#include <QString>

#include <optional>

#include "run/Spec.h"

namespace sa::cli {

/// Reads DIR/sweep.csv and DIR/sweep.json; with a spec writes DIR/spec.csv and
/// DIR/spec.md and prints the table; with plotsDir not empty draws the figures there.
/// Returns an exit code (ExitCodes.h) and prints the reason when it is not kExitOk.
int sweepReport(const QString& dir, const std::optional<Spec>& spec, const QString& plotsDir);

}  // namespace sa::cli
