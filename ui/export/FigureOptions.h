#pragma once
/// @file FigureOptions.h
/// The `gui` options for figures and clips: --screenshot FILE, --export-charts DIR with
/// --export-size,
/// --export-dpi, --export-chart, --export-format, --export-range; --record FILE with
/// --record-area. Read into GuiOptions and checked before any window exists.

#include <QCommandLineOption>
#include <QList>

#include "window/GuiOptions.h"

namespace sa::ui {

/// The options with their help texts.
QList<QCommandLineOption> figureOptions();

/// --screenshot FILE: a PNG, SVG or PDF file that can be written; false and *error
/// ("--screenshot = out.jpg: must end in .png, .svg or .pdf").
bool readScreenshotOption(const QCommandLineParser& p, GuiOptions& o, QString* error);

/// --record and --record-area (after --run-for was read: a clip needs it); false and
/// *error ("--record = x.avi: must end in .webm, .mp4 or .gif").
bool readRecordOptions(const QCommandLineParser& p, GuiOptions& o, QString* error);

/// --export-charts and its --export-* options; false and *error.
bool readExportOptions(const QCommandLineParser& p, GuiOptions& o, QString* error);

}  // namespace sa::ui
