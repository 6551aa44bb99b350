#pragma once
/// @file MetricsJson.h
/// metrics.json: every metric per joint, the finite-time bound, the status and the
/// scenario as run (a complete scenario file in its "scenario" member).

#include <QByteArray>
#include <QString>

#include "run/Runner.h"

namespace sa::cli {

QByteArray metricsJson(const RunResult& r, const QString& origin, const QString& description);

}  // namespace sa::cli
