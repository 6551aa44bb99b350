#pragma once
/// @file GuiMain.h
/// The window's entry point, called by app/main.cpp for `slidingarm` and `slidingarm gui`.

#include <QString>
#include <QStringList>

namespace sa::ui {

/// Runs the `gui` subcommand with its own arguments (argv[0] is the program,
/// then everything after "gui"); a QApplication must not exist yet. Returns the exit code.
int guiMain(int argc, char** argv);

}  // namespace sa::ui
