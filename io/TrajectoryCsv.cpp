#include "io/TrajectoryCsv.h"

#include "params/Number.h"

namespace sa::io {

const char* trajectoryCsvHeader() {
    return "t,q1,q2,dq1,dq2,qd1,qd2,e1,e2,tau1,tau2,s1,s2,"
           "dqd1,dqd2,de1,de2,taueq1,taueq2,tausw1,tausw2,dist1,dist2,statenorm1,statenorm2,"
           "qmeas1,qmeas2,dqmeas1,dqmeas2,tauapplied1,tauapplied2";
}

void appendCsvRow(std::string& out, const Sample& s) {
    constexpr NumberForm form = NumberForm::Shortest;  // the file's format: keep it
    appendNumber(out, s.t, form);
    for (const auto* v : {&s.q, &s.dq, &s.qd, &s.e, &s.tau, &s.s, &s.dqd, &s.de, &s.tauEq, &s.tauSw,
                          &s.dist, &s.stateNorm, &s.qMeas, &s.dqMeas, &s.tauApplied}) {
        out += ',';
        appendNumber(out, (*v)[0], form);
        out += ',';
        appendNumber(out, (*v)[1], form);
    }
    out += '\n';
}

TrajectoryCsvWriter::TrajectoryCsvWriter(const QString& path) : file_(path) {}

bool TrajectoryCsvWriter::open(QString* error) {
    if (!file_.open(error)) return false;
    row_ = trajectoryCsvHeader();
    row_ += '\n';
    file_.append(row_);
    return true;
}

void TrajectoryCsvWriter::add(const Sample& s) {
    row_.clear();
    appendCsvRow(row_, s);
    file_.append(row_);
    ++rows_;
}

}  // namespace sa::io
