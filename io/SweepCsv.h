#pragma once
/// @file SweepCsv.h
/// sweep.csv: one row per run and joint, in long form: the run and point index, the
/// varied values, the controller, the status and every metric the core computes.

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "run/Sweep.h"

#include <QByteArray>
#include <QString>

class QIODevice;

namespace sa::io {

/// The header row (with newline) for the varied fields' paths.
std::string sweepCsvHeader(const std::vector<std::string>& variedPaths);

/// A run's status as sweep.csv spells it: finished, diverged, partial (cut short) or
/// refused (a cross-field rule the point broke).
[[nodiscard]] const char* sweepStatus(const SweepRun& r);

/// Appends the two rows (joints 1 and 2) of one run, numbers in shortest round-trip
/// form. Status: finished, diverged (with the time of divergence), or refused (a
/// cross-field rule the point broke; the metrics are empty).
void appendSweepRows(std::string& out, const SweepRun& r);

/// One row of sweep.csv, read back.
struct SweepRow {
    std::size_t run = 0, point = 0;
    std::vector<double> values;  ///< the varied values, in the header's order
    ControllerKind controller{};
    int joint = 1;
    std::string status;  ///< finished, diverged, partial or refused
    /// The run's status (Running for partial); none for a refused point, which did not run.
    std::optional<RunStatus> runStatus;
    double time = 0.0;     ///< s, the time the run reached (of divergence, when diverged)
    JointMetrics metrics;  ///< all zero for a refused point
    std::string message;
};

/// Joint `joint`'s row of run r as SweepCsvReader reads it back from sweep.csv: the
/// window's map takes its own sweep's runs so, without the text between.
[[nodiscard]] SweepRow sweepRow(const SweepRun& r, int joint);

/// Reads a sweep.csv row by row, so memory does not grow with its size.
class SweepCsvReader {
  public:
    /// Reads the header from dev (open for reading); false with *error when it is not
    /// the header sweepCsvHeader writes.
    bool start(QIODevice& dev, QString* error);
    [[nodiscard]] const std::vector<std::string>& variedPaths() const { return varied_; }
    /// The next row into row; false at the end, or with *error set (naming the line)
    /// when a row is malformed or cut short (without its line break).
    bool next(SweepRow& row, QString* error);
    /// The last row read as it stands in the file, with its line break.
    [[nodiscard]] const QByteArray& rowText() const { return text_; }
    /// The number of the last line read (1 for the header).
    [[nodiscard]] long line() const { return line_; }

  private:
    QIODevice* dev_ = nullptr;
    std::vector<std::string> varied_;
    QByteArray text_;
    long line_ = 1;
};

/// What a sweep's file must hold: the runs [firstRun, endRun) of a plan in which run r is
/// controllers[r mod n] at point r / n, under the header of variedPaths.
struct SweepRunRange {
    std::vector<std::string> variedPaths;
    std::vector<ControllerKind> controllers;
    std::size_t firstRun = 0, endRun = 0;
    /// The varied values at a point, when the plan is at hand; not checked without it.
    std::function<std::vector<double>(std::size_t point)> values;
};

/// One run's two rows, read and checked.
struct SweepRunRows {
    SweepRow joint1, joint2;
    QByteArray text;  ///< both rows as they stand in the file
};

/// Reads a sweep.csv (whole, a shard's, or the partial one an interrupted sweep keeps) run
/// by run, checking every row against the runs it must hold: each row whole, with its line
/// break; the runs in order from firstRun, none missing, none twice, none past endRun; two
/// rows per run, joint 1 then 2, alike in point, values, controller, status, time and
/// message; the controller and point the plan gives the run (and its values, when known);
/// no run cut short. `sweep --merge` and `sweep --resume` read rows only through it.
class SweepRunReader {
  public:
    explicit SweepRunReader(SweepRunRange range)
        : range_(std::move(range)), next_(range_.firstRun) {}
    /// Reads the header; false with *error ("line 1: ...") when it is not the range's.
    bool start(QIODevice& dev, QString* error);
    /// The next run; false at the end of the range, or with *error set, naming the line.
    bool next(SweepRunRows& run, QString* error);
    /// The runs read so far.
    [[nodiscard]] std::size_t runs() const { return next_ - range_.firstRun; }

  private:
    SweepRunRange range_;
    SweepCsvReader rows_;
    std::size_t next_;  ///< the run due
};

}  // namespace sa::io
