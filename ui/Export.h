#pragma once
/// @file Export.h
/// The run and the charts written to files, atomically (QSaveFile).

#include <QSize>
#include <QString>
#include <span>

#include "sim/Sample.h"

class QWidget;

namespace sa::ui {

class ChartPanel;

/// The samples as the CLI's trajectory.csv: a header row, then one row per sample.
bool writeRunCsv(std::span<const Sample> samples, const QString& path, QString* error);

class RunList;

/// Every run's history in one long table: the trajectory.csv columns after a `run`
/// column with the run's name, the runs one after another in the list's order.
bool writeRunsCsv(const RunList& runs, const QString& path, QString* error);

/// Draws widget (e.g. a ChartPanel or one chart) into a PNG, SVG or PDF file,
/// chosen by the suffix of path, at the widget's size.
bool writeWidgetImage(QWidget& widget, const QString& path, QString* error);

}  // namespace sa::ui
