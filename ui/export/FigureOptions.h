#pragma once
/// @file FigureOptions.h
/// The `gui` options for figures and clips: --screenshot FILE, --export-charts DIR with
/// --export-size,
/// --export-dpi, --export-chart, --export-format, --export-range; --record FILE with
/// --record-area. Read into a FigureRequest (a part of GuiOptions) and checked before any
/// window exists.

#include <QCommandLineOption>
#include <QCommandLineParser>
#include <QList>
#include <QSize>
#include <QString>

namespace sa::ui {

/// The figures and clips `gui` was asked to write.
struct FigureRequest {
    QString screenshot;  ///< PNG to write after --run-for (or at once)
    /// --record FILE: a clip (.webm, .mp4, .gif) from the start to --run-for, of
    /// --record-area (the whole window, or the arm and charts: recordView).
    QString record;
    bool recordView = false;
    /// --export-charts DIR and its --export-* options: the charts as figures at the end.
    QString exportCharts;
    QSize exportPixels{1800, 1200};
    double exportDpi = 300.0;
    QString exportChart;  ///< one chart by its file stem; empty for every chart shown
    bool exportPng = true, exportSvg = false, exportPdf = false, exportWholeRun = false;
};

/// The options with their help texts.
QList<QCommandLineOption> figureOptions();

/// --screenshot FILE: a PNG, SVG or PDF file that can be written; false and *error
/// ("--screenshot = out.jpg: must end in .png, .svg or .pdf").
bool readScreenshotOption(const QCommandLineParser& p, FigureRequest& o, QString* error);

/// --record and --record-area; a clip needs --run-for (runFor > 0). False and *error
/// ("--record = x.avi: must end in .webm, .mp4 or .gif").
bool readRecordOptions(const QCommandLineParser& p, double runFor, FigureRequest& o,
                       QString* error);

/// --export-charts and its --export-* options; false and *error.
bool readExportOptions(const QCommandLineParser& p, FigureRequest& o, QString* error);

}  // namespace sa::ui
