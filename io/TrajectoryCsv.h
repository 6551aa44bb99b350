#pragma once
/// @file TrajectoryCsv.h
/// trajectory.csv: one row per control step, every number at full precision.

#include <QString>

#include <string>

#include "io/StagedFiles.h"
#include "io/StreamedFile.h"
#include "sim/Sample.h"

namespace sa::io {

/// The header row (without newline). The first 13 columns are the promised ones;
/// columns are only ever appended (the measured state and the applied torque last);
/// SI units, radians.
const char* trajectoryCsvHeader();

/// Appends one row (with newline) in shortest round-trip form.
void appendCsvRow(std::string& out, const Sample& s);

/// Streams a run's rows into a StreamedFile: it appears whole under its name at
/// commit, or not at all.
class TrajectoryCsvWriter {
  public:
    explicit TrajectoryCsvWriter(const QString& path);

    /// Opens the temporary file and writes the header; false and *error on failure.
    bool open(QString* error);
    void add(const Sample& s);
    /// Flushes, syncs and renames into place; false and *error on failure, and
    /// then the file that was there before (if any) is left as it was.
    bool commit(QString* error) { return file_.commit(error); }
    /// As commit(), under another name in the same directory (e.g. "trajectory.partial.csv").
    bool commitAs(const QString& path, QString* error) { return file_.commitAs(path, error); }
    /// Hands the file to `files`, which renames it to `path` with the rest of a result.
    bool stageAs(StagedFiles& files, const QString& path, QString* error) {
        return file_.stageAs(files, path, error);
    }
    /// Removes the temporary file now (the destructor would, later).
    void discard() { file_.discard(); }
    [[nodiscard]] long rows() const { return rows_; }

  private:
    StreamedFile file_;
    std::string row_;
    long rows_ = 0;
};

}  // namespace sa::io
