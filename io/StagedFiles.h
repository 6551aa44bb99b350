#pragma once
/// @file StagedFiles.h
/// Several files that form one result (a run's trajectory.csv and metrics.json, a
/// comparison's .csv and .md): each is written whole to a hidden temporary file
/// beside its target, and only when all are written do they take their names. If a
/// name cannot be taken, the files already renamed get their old contents back, so
/// a reader finds the old result or the new one, never a mix. A file of the old
/// result that the new one lacks can be removed in the same commit. Every temporary
/// file is named to the signal handler (run/Interrupt.h), which removes it should a
/// signal end the process.

#include <QByteArray>
#include <QString>

#include <vector>

namespace sa::io {

class StagedFiles {
  public:
    StagedFiles() = default;
    ~StagedFiles();  ///< removes every temporary file not committed
    StagedFiles(const StagedFiles&) = delete;
    StagedFiles& operator=(const StagedFiles&) = delete;

    /// Writes bytes to a temporary file beside path and syncs it to disk, creating
    /// the directory. False and *error ("path: reason", from errno) on failure.
    bool stage(const QString& path, const QByteArray& bytes, QString* error);
    /// Takes over a temporary file already written and synced (the CSV writer's):
    /// it becomes `path` at commit() or is removed.
    void adopt(const QString& temporary, const QString& path);
    /// At commit(), in the order staged, removes the file at path (if there is one) as
    /// part of the result; a failed commit puts it back.
    void remove(const QString& path);
    /// Renames every staged file into place, in the order staged; false and *error
    /// when one rename fails, after the earlier ones were undone.
    bool commit(QString* error);

  private:
    struct Entry {
        QString temporary{}, path{}, backup{};
        bool replaced = false;             ///< renamed into place (or removed, for a removal)
        bool removal = false;              ///< no temporary file: path goes
        int token = -1, backupToken = -1;  ///< for the signal handler (run/Interrupt.h)
    };
    void rollBack();
    std::vector<Entry> entries_;
};

/// A hidden name beside `path` for its temporary file, ".<name>.XXXXXX<suffix>" for
/// mkstemp (mkstemps with a suffix): with the start of <name> only where the whole would
/// not fit, so it fits in the folder whenever `path`'s own name does.
QString temporaryTemplate(const QString& path, const QString& suffix = {});

/// The longest file name the folder takes, in bytes (NAME_MAX where it does not say).
long longestName(const QString& folder);

/// The text of errno, for messages.
QString systemError(int error);

}  // namespace sa::io
