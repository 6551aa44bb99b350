#pragma once
/// @file PlotExport.h
/// The window's charts drawn offscreen to files, for `slidingarm run --plots DIR`.

#include <QString>
#include <vector>

#include "sim/Sample.h"

namespace sa::ui {

/// Writes positions, errors, torques, sliding variables and phase planes as PNG and
/// SVG files into dir (created if missing), atomically. Needs a QGuiApplication
/// (offscreen is fine). Returns false and sets *error on failure.
bool writePlots(const std::vector<Sample>& samples, const QString& dir, QString* error);

}  // namespace sa::ui
