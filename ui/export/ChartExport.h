#pragma once
/// @file ChartExport.h
/// The window's charts as figures: each chart alone at a chosen size and resolution, as
/// PNG, SVG and/or PDF, with charts.json beside them saying what made them (io/ExportRecord.h).

#include <QString>
#include <QStringList>
#include <optional>
#include <vector>

#include "plot/ChartPanel.h"
#include "plot/FigureImage.h"

namespace sa::ui {

class RunList;

/// What File > Export charts… and `gui --export-charts` ask for.
struct ChartExportOptions {
    QString dir;                                ///< created if missing
    FigureSize size{QSize(1800, 1200), 300.0};  ///< 6 × 4 in at 300 dpi
    std::vector<ChartPanel::Chart> charts;      ///< empty: every chart the window shows
    bool png = true, svg = false, pdf = false;
    bool wholeRun = false;  ///< the whole history, not the time window shown
};

/// Sizes a figure may take: 100 to 20000 px a side, 72 to 1200 dpi, and a layout of at
/// least kMinLayout (the charts' text and ticks need that much room at 96 dpi).
inline constexpr int kMinFigurePixels = 100, kMaxFigurePixels = 20000;
inline constexpr double kMinFigureDpi = 72.0, kMaxFigureDpi = 1200.0;
inline const QSize kMinLayout{320, 200};

/// Why size cannot be exported ("480 × 320 px at 300 dpi lays out at 154 × 102: ..."), or
/// an empty string when it can.
QString figureSizeProblem(const FigureSize& size);

/// The chart named by its file stem ("positions", "errors", …); nullopt for none.
std::optional<ChartPanel::Chart> chartByStem(const QString& stem);

/// Draws the shown runs of `runs` afresh into charts of the asked size, over the time window
/// that `shown` (the window's charts) shows or the whole run, and writes them with
/// charts.json, all taking their names together (io/StagedFiles.h). Returns the files
/// written (charts.json last), or nullopt and *error.
std::optional<QStringList> exportCharts(const ChartPanel& shown, const RunList& runs,
                                        const ChartExportOptions& o, QString* error);

}  // namespace sa::ui
