#include "io/TrajectoryCsv.h"

#include <QDir>
#include <QFileInfo>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include <unistd.h>

#include "params/Number.h"

namespace sa::io {

const char* trajectoryCsvHeader() {
    return "t,q1,q2,dq1,dq2,qd1,qd2,e1,e2,tau1,tau2,s1,s2,"
           "dqd1,dqd2,de1,de2,taueq1,taueq2,tausw1,tausw2,dist1,dist2,statenorm1,statenorm2";
}

void appendCsvRow(std::string& out, const Sample& s) {
    constexpr NumberForm form = NumberForm::Shortest;  // the file's format: keep it
    appendNumber(out, s.t, form);
    for (const auto* v : {&s.q, &s.dq, &s.qd, &s.e, &s.tau, &s.s, &s.dqd, &s.de, &s.tauEq, &s.tauSw,
                          &s.dist, &s.stateNorm}) {
        out += ',';
        appendNumber(out, (*v)[0], form);
        out += ',';
        appendNumber(out, (*v)[1], form);
    }
    out += '\n';
}

// QSaveFile cannot choose its final name at commit, and `run --keep-partial`
// must: so a QTemporaryFile (removed unless committed) and rename(2).
TrajectoryCsvWriter::TrajectoryCsvWriter(const QString& path)
    : path_(path),
      file_(QDir(QFileInfo(path).absolutePath())
                .filePath(QStringLiteral(".") + QFileInfo(path).fileName() +
                          QStringLiteral(".XXXXXX"))) {}

TrajectoryCsvWriter::~TrajectoryCsvWriter() = default;  // removes an uncommitted file

bool TrajectoryCsvWriter::fail(const QString& path, const QString& why, QString* error) {
    if (error) *error = path + QStringLiteral(": ") + why;
    file_.close();
    file_.remove();
    ok_ = false;
    return false;
}

bool TrajectoryCsvWriter::open(QString* error) {
    QDir().mkpath(QFileInfo(path_).absolutePath());
    if (!file_.open()) {
        if (error) *error = path_ + QStringLiteral(": ") + file_.errorString();
        return false;
    }
    buffer_ = trajectoryCsvHeader();
    buffer_ += '\n';
    return true;
}

void TrajectoryCsvWriter::add(const Sample& s) {
    appendCsvRow(buffer_, s);
    ++rows_;
    if (buffer_.size() > (1u << 20)) ok_ = flush() && ok_;
}

bool TrajectoryCsvWriter::flush() {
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

bool TrajectoryCsvWriter::stageAs(StagedFiles& files, const QString& path, QString* error) {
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
    return true;
}

void TrajectoryCsvWriter::discard() {
    file_.close();
    file_.remove();
    ok_ = false;
}

bool TrajectoryCsvWriter::commitAs(const QString& path, QString* error) {
    StagedFiles files;
    return stageAs(files, path, error) && files.commit(error);
}

}  // namespace sa::io
