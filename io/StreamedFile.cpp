#include "io/StreamedFile.h"

#include <QDir>
#include <QFileInfo>

#include <cerrno>
#include <cstring>

#include <unistd.h>

#include <utility>

#include "run/Interrupt.h"

namespace sa::io {

// QSaveFile cannot choose its final name at commit, and `run --keep-partial`
// must: so a QTemporaryFile (removed unless committed) and rename(2).
StreamedFile::StreamedFile(const QString& path) : path_(path), file_(temporaryTemplate(path)) {}

// file_ removes an uncommitted file; a named one goes here, while the handler knows it.
StreamedFile::~StreamedFile() {
    if (token_ >= 0) file_.remove();
    forgetTemporary(token_);
}

bool StreamedFile::fail(const QString& path, const QString& why, QString* error) {
    if (error) *error = path + QStringLiteral(": ") + why;
    file_.close();
    file_.remove();
    forgetTemporary(std::exchange(token_, -1));
    ok_ = false;
    return false;
}

bool StreamedFile::open(QString* error) {
    QDir().mkpath(QFileInfo(path_).absolutePath());
    if (!file_.open()) {
        if (error) *error = path_ + QStringLiteral(": ") + file_.errorString();
        return false;
    }
    // On Linux the file has no name until stageAs() gives it one, and goes with the process;
    // where it has one from the start, the signal handler must know it.
    if (file_.exists()) token_ = rememberTemporary(QFile::encodeName(file_.fileName()).constData());
    return true;
}

void StreamedFile::append(std::string_view text) {
    buffer_ += text;
    if (buffer_.size() > (1u << 20)) ok_ = flush() && ok_;
}

bool StreamedFile::flush() {
    if (!ok_ || !file_.isOpen()) {
        buffer_.clear();
        return false;
    }
    const auto n = static_cast<qint64>(buffer_.size());
    errno = 0;
    const bool ok = file_.write(buffer_.data(), n) == n && file_.flush();
    buffer_.clear();
    // QFileDevice may report a short write as "Unknown error"; errno says why.
    if (!ok && why_.isEmpty())
        why_ = errno != 0 ? QString::fromLocal8Bit(std::strerror(errno)) : file_.errorString();
    return ok;
}

bool StreamedFile::stageAs(StagedFiles& files, const QString& path, QString* error) {
    if (!file_.isOpen()) return fail(path, QStringLiteral("not open"), error);
    ok_ = flush() && ok_;
    if (!ok_) return fail(path, why_.isEmpty() ? file_.errorString() : why_, error);
    // The data reaches the disk before the name does, so a crash cannot leave
    // a whole-looking file with missing rows.
    if (::fsync(file_.handle()) != 0) return fail(path, systemError(errno), error);
    file_.setPermissions(QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ReadGroup |
                         QFileDevice::ReadOther);
    const QString temporary = file_.fileName();
    file_.close();
    file_.setAutoRemove(false);  // `files` owns it now
    files.adopt(temporary, path);
    forgetTemporary(std::exchange(token_, -1));
    return true;
}

void StreamedFile::discard() {
    file_.close();
    file_.remove();
    forgetTemporary(std::exchange(token_, -1));
    ok_ = false;
}

bool StreamedFile::commitAs(const QString& path, QString* error) {
    StagedFiles files;
    return stageAs(files, path, error) && files.commit(error);
}

}  // namespace sa::io
