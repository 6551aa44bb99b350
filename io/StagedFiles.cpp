#include "io/StagedFiles.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>

#include "run/Interrupt.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <utility>

namespace sa::io {

namespace {

QByteArray native(const QString& path) {
    return QFile::encodeName(path);
}

bool fail(const QString& path, int err, QString* error) {
    if (error) *error = path + QStringLiteral(": ") + systemError(err);
    return false;
}

}  // namespace

QString systemError(int error) {
    return QString::fromLocal8Bit(std::strerror(error));
}

long longestName(const QString& folder) {
    const long n = ::pathconf(native(folder).constData(), _PC_NAME_MAX);
    return n > 0 ? n : NAME_MAX;
}

QString temporaryTemplate(const QString& path, const QString& suffix) {
    const QFileInfo info(path);
    // Hidden by the dot, unique by the six letters mkstemp fills in: the name between
    // them is only for a reader, so it keeps as much of its start as fits.
    const QString tail = QStringLiteral(".XXXXXX") + suffix;
    const qsizetype room = longestName(info.absolutePath()) - 1 - native(tail).size();
    QString name = info.fileName();
    while (!name.isEmpty() && native(name).size() > room)
        name.chop(name.size() > 1 && name.back().isLowSurrogate() ? 2 : 1);
    return QDir(info.absolutePath()).filePath(QStringLiteral(".") + name + tail);
}

StagedFiles::~StagedFiles() {
    for (const Entry& e : entries_) {
        if (!e.replaced && !e.removal) ::unlink(native(e.temporary).constData());
        forgetTemporary(e.token);
    }
}

bool StagedFiles::stage(const QString& path, const QByteArray& bytes, QString* error) {
    const QFileInfo info(path);
    if (!QDir().mkpath(info.absolutePath())) {
        if (error) *error = info.path() + QStringLiteral(": cannot create the directory");
        return false;
    }
    QByteArray name = native(temporaryTemplate(path));
    const int fd = ::mkstemp(name.data());
    if (fd < 0) return fail(path, errno, error);
    entries_.push_back({.temporary = QFile::decodeName(name),
                        .path = info.absoluteFilePath(),
                        .token = rememberTemporary(name.constData())});
    const char* p = bytes.constData();
    qsizetype left = bytes.size();
    while (left > 0) {
        const ssize_t n = ::write(fd, p, static_cast<std::size_t>(left));
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            const int err = n < 0 ? errno : ENOSPC;
            ::close(fd);
            return fail(path, err, error);
        }
        p += n;
        left -= n;
    }
    // The data reaches the disk before the name does: a crash cannot leave a
    // whole-looking file with missing bytes.
    if (::fchmod(fd, 0644) != 0 || ::fsync(fd) != 0) {
        const int err = errno;
        ::close(fd);
        return fail(path, err, error);
    }
    if (::close(fd) != 0) return fail(path, errno, error);
    return true;
}

void StagedFiles::adopt(const QString& temporary, const QString& path) {
    entries_.push_back({.temporary = temporary,
                        .path = QFileInfo(path).absoluteFilePath(),
                        .token = rememberTemporary(native(temporary).constData())});
}

void StagedFiles::remove(const QString& path) {
    entries_.push_back({.path = QFileInfo(path).absoluteFilePath(), .removal = true});
}

bool StagedFiles::commit(QString* error) {
    writePauseForTest();
    for (Entry& e : entries_) {
        const QByteArray to = native(e.path);
        struct stat st {};
        const bool exists = ::lstat(to.constData(), &st) == 0 && S_ISREG(st.st_mode);
        if (e.removal && !exists) continue;  // nothing to remove, nothing to put back
        if (exists) {
            // Keep the old file under a second name until every new one is in place.
            QByteArray backup = native(temporaryTemplate(e.path, QStringLiteral(".old")));
            const int fd = ::mkstemps(backup.data(), 4);
            if (fd < 0 || ::close(fd) != 0 || ::unlink(backup.constData()) != 0 ||
                ::link(to.constData(), backup.constData()) != 0) {
                const int err = errno;
                rollBack();
                return fail(e.path, err, error);
            }
            e.backup = QFile::decodeName(backup);
            e.backupToken = rememberTemporary(backup.constData());
        }
        if (e.removal) {
            // The backup holds the file until the commit is whole.
            if (::unlink(to.constData()) != 0) {
                const int err = errno;
                ::unlink(native(e.backup).constData());
                forgetTemporary(std::exchange(e.backupToken, -1));
                e.backup.clear();
                rollBack();
                return fail(e.path, err, error);
            }
            e.replaced = true;
            continue;
        }
        if (std::rename(native(e.temporary).constData(), to.constData()) != 0) {
            const int err = errno;
            if (!e.backup.isEmpty()) ::unlink(native(e.backup).constData());
            forgetTemporary(std::exchange(e.backupToken, -1));
            e.backup.clear();
            rollBack();
            return fail(e.path, err, error);
        }
        e.replaced = true;
        forgetTemporary(std::exchange(e.token, -1));
    }
    for (Entry& e : entries_) {
        if (!e.backup.isEmpty()) ::unlink(native(e.backup).constData());
        forgetTemporary(std::exchange(e.backupToken, -1));
    }
    entries_.clear();
    return true;
}

void StagedFiles::rollBack() {
    for (Entry& e : entries_) {
        if (!e.replaced) continue;
        if (e.backup.isEmpty() && !e.removal)
            ::unlink(native(e.path).constData());  // there was no file before
        else
            std::rename(native(e.backup).constData(), native(e.path).constData());
        forgetTemporary(std::exchange(e.backupToken, -1));
        e.backup.clear();  // `replaced` stays: the temporary file is gone either way
    }
}

}  // namespace sa::io
