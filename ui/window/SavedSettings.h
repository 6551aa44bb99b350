#pragma once
/// @file SavedSettings.h
/// The settings file the window keeps between sessions (QSettings: the last
/// scenario, the layout, the view), and what happens when it cannot be read.

#include <QString>

#include "sim/Scenario.h"

namespace sa::ui {

/// The scenario saved last time, or the default one. When the file cannot be read
/// (a format error, or a scenario that no longer parses), it is moved aside to
/// FILE.corrupt, so nothing is lost and the next save starts clean, and *notice gets
/// one line that says so; *notice stays empty otherwise.
Scenario readSavedScenario(QString* notice);

}  // namespace sa::ui
