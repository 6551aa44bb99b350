#pragma once
/// @file StreamedFile.h
/// A text file too long to hold in memory (a run's trajectory, a sweep's table),
/// streamed into a hidden temporary file beside its target. It appears whole under
/// its name at commit (an atomic rename, as QSaveFile does) or is removed: an
/// interrupted or failed write never leaves a truncated file that looks whole.

#include <QString>
#include <QTemporaryFile>

#include <string>
#include <string_view>

#include "io/StagedFiles.h"

namespace sa::io {

class StreamedFile {
  public:
    explicit StreamedFile(const QString& path);
    ~StreamedFile();  ///< removes an uncommitted file
    StreamedFile(const StreamedFile&) = delete;
    StreamedFile& operator=(const StreamedFile&) = delete;

    /// Opens the temporary file (creating the directory); false and *error on failure.
    bool open(QString* error);
    /// Appends text; written out in blocks of about 1 MiB.
    void append(std::string_view text);
    /// Flushes, syncs and renames into place; false and *error on failure, and
    /// then the file that was there before (if any) is left as it was.
    bool commit(QString* error) { return commitAs(path_, error); }
    /// As commit(), under another name in the same directory (e.g. "x.partial.csv").
    bool commitAs(const QString& path, QString* error);
    /// Flushes and syncs, then hands the file to `files`, which renames it to `path`
    /// (same directory) together with the rest of a result; false and *error on failure.
    bool stageAs(StagedFiles& files, const QString& path, QString* error);
    /// Removes the temporary file now (the destructor would, later).
    void discard();
    [[nodiscard]] const QString& path() const { return path_; }

  private:
    bool flush();
    bool fail(const QString& path, const QString& why, QString* error);
    QString path_;
    QTemporaryFile file_;
    std::string buffer_;
    QString why_;  ///< the first write error
    bool ok_ = true;
    int token_ = -1;  ///< the temporary file's name for the signal handler, when it has one
};

}  // namespace sa::io
