#pragma once
/// @file SweepFiles.h
/// What `sweep`, `sweep --merge` and `sweep --resume` share about a sweep's files.

#include <QByteArray>
#include <QCommandLineParser>
#include <QJsonObject>
#include <QString>

namespace sa::cli {

/// True when two sweep.json documents describe the same plan: grid or draws, scenario,
/// controllers and run count (not the part done, the wall time or the tallies).
bool samePlan(const QJsonObject& a, const QJsonObject& b);

/// Reads a whole file; false and *error ("path: reason") when it cannot.
bool readWholeFile(const QString& path, QByteArray& out, QString* error);

/// `sweep --merge DIR... --out DIR`.
int sweepMerge(const QCommandLineParser& p);

}  // namespace sa::cli
