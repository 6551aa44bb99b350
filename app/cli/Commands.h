#pragma once
/// @file Commands.h
/// The subcommands of `slidingarm`; each takes the program's arguments without the
/// subcommand's name ([program, options...]) and returns the exit code.

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QStringList>

#include <memory>
#include <optional>

#include "io/ScenarioIo.h"

namespace sa::cli {

int runCommand(const QStringList& args);

/// What `run` was asked: its parsed options and the scenario with their overrides.
struct RunRequest {
    QCommandLineParser parser;
    QString spec;
    io::ScenarioFile file;
};
/// Parses and validates `run`'s arguments exactly as runCommand does, running nothing:
/// an exit code when they are refused (the message printed) or answered (--help),
/// nullopt when the run would start. The command-line fuzzer drives this.
std::optional<int> parseRun(const QStringList& args, RunRequest& out);
int compareCommand(const QStringList& args);
int sweepCommand(const QStringList& args);
int tuneCommand(const QStringList& args);
int studyCommand(const QStringList& args);
int presetsCommand(const QStringList& args);
int schemaCommand(const QStringList& args);
int benchCommand(const QStringList& args);

/// The top-level usage text.
void printUsage(bool toStderr);

/// The Qt application object the subcommand needs: a QApplication (offscreen when
/// no platform is set) for `run --plots`, a QCoreApplication otherwise.
std::unique_ptr<QCoreApplication> makeApplication(int& argc, char** argv);

}  // namespace sa::cli
