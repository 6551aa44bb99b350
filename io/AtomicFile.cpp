#include "io/AtomicFile.h"

#include <QDir>
#include <QFileInfo>

#include "io/StagedFiles.h"

namespace sa::io {

bool makeDirectory(const QString& dir, QString* error) {
    if (QDir().mkpath(dir)) return true;
    if (error) *error = dir + QStringLiteral(": cannot create the directory");
    return false;
}

bool writeFileAtomically(const QString& path, const QByteArray& bytes, QString* error) {
    StagedFiles file;
    return file.stage(path, bytes, error) && file.commit(error);
}

}  // namespace sa::io
