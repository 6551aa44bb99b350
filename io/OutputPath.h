#pragma once
/// @file OutputPath.h
/// Whether a file or a folder can be written where a command is asked to write it,
/// looked at before the work that makes it: a scripted window refuses a bad output
/// before it opens, not after it ran.

#include <QString>

namespace sa::io {

/// What keeps `path` from being written as a file (new, or over an old one), or an
/// empty string: it is a folder, its folder is a file, is missing (and may not be
/// made), or cannot be written, or its name is longer than the folder takes. E.g.
/// "its name is 256 bytes, more than the 255 a file name can have here".
QString fileOutputProblem(const QString& path, bool mayMakeFolder);

/// The same for a folder to write files into, made with its parents when missing.
QString folderOutputProblem(const QString& dir);

}  // namespace sa::io
