#include "io/OutputPath.h"

#include <QFile>
#include <QFileInfo>

#include <unistd.h>
#include <cerrno>

#include "io/StagedFiles.h"

namespace sa::io {

namespace {

// The folder `dir`, or the nearest of its parents that exists (a missing folder is
// made there); empty when it may not be made and is missing.
QString existingFolder(const QString& dir, bool mayMake) {
    QString at = QFileInfo(dir).absoluteFilePath();
    while (!QFileInfo::exists(at)) {
        if (!mayMake) return {};
        at = QFileInfo(at).absolutePath();
    }
    return at;
}

// Why files cannot be made in the existing `at`, or an empty string.
QString writableProblem(const QString& at) {
    if (!QFileInfo(at).isDir()) return at + QStringLiteral(" is a file, not a folder");
    if (::access(QFile::encodeName(at).constData(), W_OK | X_OK) != 0)
        return QStringLiteral("the folder %1 cannot be written: %2").arg(at, systemError(errno));
    return {};
}

}  // namespace

QString fileOutputProblem(const QString& path, bool mayMakeFolder) {
    const QFileInfo info(path);
    if (info.isDir()) return QStringLiteral("is a folder");
    const QString at = existingFolder(info.absolutePath(), mayMakeFolder);
    if (at.isEmpty())
        return QStringLiteral("the folder %1 does not exist").arg(info.absolutePath());
    if (QString why = writableProblem(at); !why.isEmpty()) return why;
    const qsizetype bytes = QFile::encodeName(info.fileName()).size();
    const long most = longestName(at);
    if (bytes > most)
        return QStringLiteral("its name is %1 bytes, more than the %2 a file name can have here")
            .arg(bytes)
            .arg(most);
    return {};
}

QString folderOutputProblem(const QString& dir) {
    const QFileInfo info(dir);
    if (info.exists() && !info.isDir()) return QStringLiteral("is a file, not a folder");
    return writableProblem(existingFolder(dir, true));
}

}  // namespace sa::io
