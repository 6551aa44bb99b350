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
    if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size() || !f.commit()) {
        if (error) *error = path + QStringLiteral(": ") + f.errorString();
        return false;
    }
    return true;
}

}  // namespace sa::io
