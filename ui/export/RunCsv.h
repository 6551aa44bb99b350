#pragma once
/// @file RunCsv.h
/// The window's runs written as CSV files, atomically, each with its record beside it.

#include <QByteArray>
#include <QString>
#include <span>

#include "sim/Sample.h"

namespace sa::ui {

class RunList;

/// The samples as the CLI's trajectory.csv: a header row, then one row per sample. With a
/// record (io/ExportRecord.h), its JSON goes beside, as <name>.csv.json (io::recordPathFor);
/// both files take their names together (io/StagedFiles.h) or neither does.
bool writeRunCsv(std::span<const Sample> samples, const QString& path, QString* error,
                 const QByteArray& record = {});

/// Every run's history in one long table: the trajectory.csv columns after a `run`
/// column with the run's name, the runs one after another in the list's order.
bool writeRunsCsv(const RunList& runs, const QString& path, QString* error,
                  const QByteArray& record = {});

}  // namespace sa::ui
