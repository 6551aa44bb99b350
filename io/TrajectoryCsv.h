#pragma once
/// @file TrajectoryCsv.h
/// trajectory.csv: one row per control step, every number at full precision.

#include <QString>
#include <QTemporaryFile>

#include <string>

#include "io/StagedFiles.h"
#include "sim/Sample.h"

namespace sa::io {

/// The header row (without newline). The first 13 columns are the promised ones;
/// SI units, radians.
const char* trajectoryCsvHeader();

/// Appends one row (with newline) in shortest round-trip form.
void appendCsvRow(std::string& out, const Sample& s);

/// Streams rows into a hidden temporary file beside the target, which appears
/// whole under its name at commit() (an atomic rename, as QSaveFile does) or is
/// removed: an interrupted or failed run never leaves a truncated file that looks whole.
class TrajectoryCsvWriter {
  public:
    explicit TrajectoryCsvWriter(const QString& path);
    ~TrajectoryCsvWriter();
    TrajectoryCsvWriter(const TrajectoryCsvWriter&) = delete;
    TrajectoryCsvWriter& operator=(const TrajectoryCsvWriter&) = delete;

    /// Opens the temporary file and writes the header; false and *error on failure.
    bool open(QString* error);
    void add(const Sample& s);
    /// Flushes, syncs and renames into place; false and *error on failure, and
    /// then the file that was there before (if any) is left as it was.
    bool commit(QString* error) { return commitAs(path_, error); }
    /// As commit(), under another name in the same directory (e.g. "trajectory.partial.csv").
    bool commitAs(const QString& path, QString* error);
    /// Flushes and syncs, then hands the file to `files`, which renames it to `path`
    /// (same directory) together with the rest of a result; false and *error on failure.
    bool stageAs(StagedFiles& files, const QString& path, QString* error);
    /// Removes the temporary file now (the destructor would, later).
    void discard();
    [[nodiscard]] long rows() const { return rows_; }

  private:
    bool flush();
    bool fail(const QString& path, const QString& why, QString* error);
    QString path_;
    QTemporaryFile file_;
    std::string buffer_;
    QString why_;  ///< the first write error
    long rows_ = 0;
    bool ok_ = true;
};

}  // namespace sa::io
