#pragma once
/// @file AtomicFile.h
/// Whole files written atomically: readers see the old file or the new one, never half.

#include <QByteArray>
#include <QString>

namespace sa::io {

/// Writes bytes to a temporary file beside path, syncs it and renames it into place,
/// creating the parent directory (io/StagedFiles.h for several files at once).
/// Returns false and sets *error ("path: reason") on failure.
bool writeFileAtomically(const QString& path, const QByteArray& bytes, QString* error);

/// Creates dir and its parents; returns false and sets *error on failure.
bool makeDirectory(const QString& dir, QString* error);

/// Whether files can be made in the existing directory dir, found by making and
/// removing a hidden one; false and *error ("dir: reason") when not.
bool checkWritable(const QString& dir, QString* error);

}  // namespace sa::io
