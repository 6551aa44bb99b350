#pragma once
/// @file MetricsJson.h
/// metrics.json: every metric per joint, the finite-time bound, the status and the
/// scenario as run (a complete scenario file in its "scenario" member).

#include <QByteArray>
#include <QString>

#include "run/Runner.h"

namespace sa::cli {

/// "finished", "diverged" or "running".
const char* statusName(RunStatus s);
/// statusName(r.status), or "partial" for a run stopped by a signal before its end.
const char* statusName(const RunResult& r);

QByteArray metricsJson(const RunResult& r, const QString& origin, const QString& description);

}  // namespace sa::cli
