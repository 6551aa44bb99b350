#pragma once
/// @file TrajectoryCsv.h
/// trajectory.csv: one row per control step, every number at full precision.

#include <QSaveFile>
#include <QString>

#include <string>

#include "sim/Sample.h"

namespace sa::io {

/// The header row (without newline). The first 13 columns are the promised ones;
/// SI units, radians.
const char* trajectoryCsvHeader();

/// Appends one row (with newline) in shortest round-trip form.
void appendCsvRow(std::string& out, const Sample& s);

/// Streams rows into a file that appears atomically at commit().
class TrajectoryCsvWriter {
  public:
    explicit TrajectoryCsvWriter(const QString& path);
    /// Opens the file and writes the header; false and *error on failure.
    bool open(QString* error);
    void add(const Sample& s);
    /// Flushes and renames into place; false and *error on failure.
    bool commit(QString* error);
    [[nodiscard]] long rows() const { return rows_; }

  private:
    bool flush();
    QSaveFile file_;
    std::string buffer_;
    long rows_ = 0;
    bool ok_ = true;
};

}  // namespace sa::io
