#pragma once
/// @file Commands.h
/// The subcommands of `slidingarm`; each takes the program's arguments without the
/// subcommand's name ([program, options...]) and returns the exit code.

#include <QCoreApplication>
#include <QStringList>
#include <memory>

namespace sa::cli {

int runCommand(const QStringList& args);
int compareCommand(const QStringList& args);
int presetsCommand(const QStringList& args);
int schemaCommand(const QStringList& args);
int benchCommand(const QStringList& args);

/// The top-level usage text.
void printUsage(bool toStderr);

/// The Qt application object the subcommand needs: a QApplication (offscreen when
/// no platform is set) for `run --plots`, a QCoreApplication otherwise.
std::unique_ptr<QCoreApplication> makeApplication(int& argc, char** argv);

}  // namespace sa::cli
