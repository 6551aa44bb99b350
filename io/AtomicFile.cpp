#include "io/AtomicFile.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>

#include <unistd.h>
#include <cerrno>
#include <cstdlib>

#include "io/StagedFiles.h"

namespace sa::io {

bool makeDirectory(const QString& dir, QString* error) {
    if (QDir().mkpath(dir)) return true;
    if (error) *error = dir + QStringLiteral(": cannot create the directory");
    return false;
}

bool checkWritable(const QString& dir, QString* error) {
    QByteArray name = QFile::encodeName(temporaryTemplate(QDir(dir).filePath("write-check")));
    const int fd = ::mkstemp(name.data());
    if (fd < 0) {
        if (error) *error = dir + QStringLiteral(": ") + systemError(errno);
        return false;
    }
    ::close(fd);
    ::unlink(name.constData());
    return true;
}

bool writeFileAtomically(const QString& path, const QByteArray& bytes, QString* error) {
    StagedFiles file;
    return file.stage(path, bytes, error) && file.commit(error);
}

}  // namespace sa::io
