#pragma once
/// @file SweepCsv.h
/// sweep.csv: one row per run and joint, in long form: the run and point index, the
/// varied values, the controller, the status and every metric the core computes.

#include <optional>
#include <string>
#include <vector>

#include "run/Sweep.h"

#include <QString>

class QIODevice;

namespace sa::io {

/// The header row (with newline) for the varied fields' paths.
std::string sweepCsvHeader(const std::vector<std::string>& variedPaths);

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

/// Reads a sweep.csv row by row, so memory does not grow with its size.
class SweepCsvReader {
  public:
    /// Reads the header from dev (open for reading); false with *error when it is not
    /// the header sweepCsvHeader writes.
    bool start(QIODevice& dev, QString* error);
    [[nodiscard]] const std::vector<std::string>& variedPaths() const { return varied_; }
    /// The next row into row; false at the end, or with *error set (naming the line)
    /// when a row is malformed.
    bool next(SweepRow& row, QString* error);

  private:
    QIODevice* dev_ = nullptr;
    std::vector<std::string> varied_;
    long line_ = 1;
};

}  // namespace sa::io
