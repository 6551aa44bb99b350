#pragma once
/// @file SweepFiles.h
/// What `sweep`, `sweep --merge` and `sweep --resume` share about a sweep's files.

#include <QByteArray>
#include <QCommandLineParser>
#include <QJsonObject>
#include <QString>

#include <cstddef>
#include <functional>
#include <map>
#include <optional>

#include "io/SweepCsv.h"

namespace sa::io {
class StreamedFile;
}

namespace sa::cli {

/// The first part of the plan in which two sweep.json documents differ: "grid",
/// "monteCarlo", "scenario", "controllers" or "runs" (not the part done, the wall time or
/// the tallies); nullptr when they describe the same plan.
const char* planDifference(const QJsonObject& a, const QJsonObject& b);

/// Reads a whole file; false and *error ("path: reason") when it cannot.
bool readWholeFile(const QString& path, QByteArray& out, QString* error);

/// Reads the sweep.csv at path run by run through io::SweepRunReader, so every row is
/// checked against `range`, and hands each run to onRun. False and *error ("path: line N:
/// what") at the first row that is not as the range wants it.
bool readSweepRuns(const QString& path, io::SweepRunRange range,
                   const std::function<void(const io::SweepRunRows&)>& onRun, QString* error);

/// One controller's runs by status, as sweep.json's "status" counts them.
struct StatusCount {
    std::size_t finished = 0, diverged = 0, refused = 0;
    /// Counts a run by its status ("refused", "diverged", else finished).
    void add(const std::string& status);
};
using StatusTally = std::map<ControllerKind, StatusCount>;

/// sweep.json's "status": per controller, {"finished", "diverged", "refused"}.
QJsonObject statusJson(const StatusTally& tally);

/// sweep.json of the runs [range.begin, range.end) of plan, `done` of them done in `wall`
/// seconds, tally their statuses.
[[nodiscard]] QByteArray sweepJson(const SweepPlan& plan, const QString& spec, RunRange range,
                                   std::size_t done, double wall, const StatusTally& tally);

/// `--resume DIR`: carries the runs the interrupted sweep in DIR kept over into csv and
/// tally, every row read and checked as merge checks a shard's. The number of runs carried,
/// or none after printing why not: a damaged partial sweep is refused whole, since rows
/// that parse may still have been changed.
std::optional<std::size_t> carryOver(const QString& dir, const SweepPlan& plan,
                                     const QString& source, RunRange range, io::StreamedFile& csv,
                                     StatusTally& tally);

/// `sweep --merge DIR... --out DIR`.
int sweepMerge(const QCommandLineParser& p);

}  // namespace sa::cli
