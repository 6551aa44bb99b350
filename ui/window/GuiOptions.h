#pragma once
/// @file GuiOptions.h
/// The `gui` subcommand's options, read and checked before any window exists, so
/// a wrong one is refused (exit 2, one line naming it) and a test needs no display.

#include <QCommandLineParser>
#include <QSize>
#include <QString>
#include <QStringList>

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "control/ControllerRegistry.h"
#include "export/FigureOptions.h"

namespace sa::ui {

/// What `slidingarm gui` was asked to do; the figures and clips to write are its
/// FigureRequest (export/FigureOptions.h).
struct GuiOptions : FigureRequest {
    QString scenario;     ///< file or :preset; empty for the default
    double runFor = 0.0;  ///< sim time to run to, then pause; 0 when not asked
    double speed = 1.0;   ///< sim time per wall time; 0 for as fast as possible
    double profileSeconds = 0.0;
    int latencyCount = 0;
    /// --profile-catch-up: runs added one after another (each caught up, then removed).
    int catchUpCount = 0;
    double timeWindow = 0.0;  ///< the charts' time window; 0 keeps the saved one
    double duration = 0.0;    ///< --duration: overrides loop.duration; 0 keeps the scenario's
    bool quit = false;
    bool fresh = false;
    bool presentation = false;  ///< open in presentation mode (F11)
    QSize size;                 ///< --size: the window's size; invalid to fit the screen
    /// --compare: the laws to run side by side on the scenario (at most 8); empty for one run.
    std::vector<ControllerKind> compare;
    /// --lesson KEY: the index of the lesson to open (Help > Lessons); < 0 for none.
    int lesson = -1;
    /// --branch-at: sim time to branch the first run at (before --run-for); < 0 for none.
    double branchAt = -1.0;
    /// --set FIELD=VALUE, in order: the branch's changed settings, each in its field's range.
    std::vector<std::pair<std::string, double>> sets;

    /// A scripted run (run-for, screenshot, quit, a profile) neither reads nor
    /// writes the saved settings, and neither does --fresh.
    [[nodiscard]] bool scripted() const;
    /// One of the profiles was asked for (with --run-for, the window first runs there).
    [[nodiscard]] bool profiling() const {
        return profileSeconds > 0.0 || latencyCount > 0 || catchUpCount > 0;
    }
    [[nodiscard]] bool usesSavedSettings() const { return !scripted() && !fresh; }
};

/// Adds the options, with their help texts, to p.
void describeGuiOptions(QCommandLineParser& p);

/// Reads args (args[0] is the program). On a usage error returns nullopt and puts
/// the one-line message ("--speed = nan: must be 0 or lie in [0.1, 10]") in *error.
std::optional<GuiOptions> parseGuiOptions(const QStringList& args, QString* error);

}  // namespace sa::ui
