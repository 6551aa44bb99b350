#pragma once
/// @file CommandLine.h
/// What every subcommand shares: parsing with --help/--version, the scenario with
/// its command-line overrides, the output directory, the metrics table.

#include <QCommandLineParser>
#include <QString>
#include <QStringList>

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "io/OptionText.h"
#include "io/ScenarioIo.h"
#include "run/Runner.h"

namespace sa::cli {

// The refused-option form shared with the window's command line.
using io::optionError;
using io::shownValue;

/// Parses args for subcommand `name`; on --help or --version prints and returns an
/// exit code, on a usage error prints it and returns kExitBadInput; nullopt to go on.
/// Refused as usage errors: an option given twice (which one counts would be a guess),
/// an option with an empty value, an empty positional argument.
/// Options in `repeatable` may be given more than once.
std::optional<int> parseOrExit(QCommandLineParser& p, const QStringList& args, const char* name,
                               const QStringList& repeatable = {});

/// The positional SCENARIO ("Scenario file, or :preset (presetHint).") and --out DIR.
void addScenarioAndOut(QCommandLineParser& p, const QString& presetHint);

/// --controllers a,b,...|all, the registry's names in its help.
void addControllersOption(QCommandLineParser& p);

/// The options --plant, --duration (and --controller when withController).
void addScenarioOptions(QCommandLineParser& p, bool withController);

/// Loads the scenario spec and applies --plant, --controller, --duration; validates
/// the result. Throws io::ScenarioError naming the file or the option.
io::ScenarioFile loadWithOverrides(const QString& spec, const QCommandLineParser& p);

/// --out, or slidingarm-out/<scenario name>.
QString outputDirectory(const QCommandLineParser& p, const QString& spec);

/// The registry's controller names, "nftsmc-t2, nftsmc, ...", for help and messages.
QString controllerList();

/// --controllers: a comma-separated list of registry names, or "all" (also the
/// default); false after printing the refusal.
bool readControllers(const QCommandLineParser& p, std::vector<ControllerKind>& kinds);

/// Prints "command line: --name = value: why" and returns false: the refusal of option
/// `name` (without the dashes).
bool refuseOption(const QString& name, const QString& value, const QString& why);

/// Option `name` (without the dashes) as a whole number in [lo, hi] into out, left alone
/// when the option is not given; false after printing the refusal.
bool readWholeNumber(const QCommandLineParser& p, const QString& name, qulonglong lo, qulonglong hi,
                     qulonglong& out);

/// --jobs: threads, a whole number in [0, 1024] (0: one per core), left alone when not
/// given; false after printing the refusal.
bool readJobs(const QCommandLineParser& p, std::size_t& jobs);

/// Prints a message to stderr, one line.
void printError(const QString& message);

/// Rows of the metrics table: "label joint rms max|e| settle chatter max|τ| ∫τ²".
std::string metricsHeader(int labelWidth);
std::string metricsRow(const std::string& label, int labelWidth, int joint, const JointMetrics& m);

}  // namespace sa::cli
