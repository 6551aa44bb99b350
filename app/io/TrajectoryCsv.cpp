#include "io/TrajectoryCsv.h"

#include <QDir>
#include <QFileInfo>

#include "io/Number.h"

namespace sa::io {

const char* trajectoryCsvHeader() {
    return "t,q1,q2,dq1,dq2,qd1,qd2,e1,e2,tau1,tau2,s1,s2,"
           "dqd1,dqd2,de1,de2,taueq1,taueq2,tausw1,tausw2,dist1,dist2";
}

void appendCsvRow(std::string& out, const Sample& s) {
    appendShortest(out, s.t);
    for (const auto* v :
         {&s.q, &s.dq, &s.qd, &s.e, &s.tau, &s.s, &s.dqd, &s.de, &s.tauEq, &s.tauSw, &s.dist}) {
        out += ',';
        appendShortest(out, (*v)[0]);
        out += ',';
        appendShortest(out, (*v)[1]);
    }
    out += '\n';
}

TrajectoryCsvWriter::TrajectoryCsvWriter(const QString& path) : file_(path) {}

bool TrajectoryCsvWriter::open(QString* error) {
    QDir().mkpath(QFileInfo(file_.fileName()).absolutePath());
    if (!file_.open(QIODevice::WriteOnly)) {
        if (error) *error = file_.fileName() + QStringLiteral(": ") + file_.errorString();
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
    const auto n = static_cast<qint64>(buffer_.size());
    const bool ok = file_.write(buffer_.data(), n) == n;
    buffer_.clear();
    return ok;
}

bool TrajectoryCsvWriter::commit(QString* error) {
    ok_ = flush() && ok_;
    if (!ok_ || !file_.commit()) {
        if (error) *error = file_.fileName() + QStringLiteral(": ") + file_.errorString();
        return false;
    }
    return true;
}

}  // namespace sa::io
