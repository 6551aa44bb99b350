#include "io/AtomicFile.h"

#include <QDir>
#include <QFileInfo>
#include <QSaveFile>

namespace sa::io {

bool makeDirectory(const QString& dir, QString* error) {
    if (QDir().mkpath(dir)) return true;
    if (error) *error = dir + QStringLiteral(": cannot create the directory");
    return false;
}

bool writeFileAtomically(const QString& path, const QByteArray& bytes, QString* error) {
    if (!makeDirectory(QFileInfo(path).absolutePath(), error)) return false;
    QSaveFile f(path);
    // flush() before commit(): Qt 6.4's commit() returns true when its own final
    // flush fails (a full disk), and renames an empty file over the old one.
    // cancelWriting() makes commit() drop the temporary file and keep the old one.
    const bool written =
        f.open(QIODevice::WriteOnly) && f.write(bytes) == bytes.size() && f.flush();
    if (!written) f.cancelWriting();
    if (!written || !f.commit()) {
        if (error) *error = path + QStringLiteral(": ") + f.errorString();
        return false;
    }
    return true;
}

}  // namespace sa::io
