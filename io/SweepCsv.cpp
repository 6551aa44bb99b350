#include "io/SweepCsv.h"

#include "io/CsvCell.h"
#include "params/Number.h"

namespace sa::io {

namespace {

constexpr NumberForm kForm = NumberForm::Shortest;

void appendOptional(std::string& out, const std::optional<double>& v) {
    if (v) appendNumber(out, *v, kForm);
}

}  // namespace

std::string sweepCsvHeader(const std::vector<std::string>& variedPaths) {
    std::string h = "run,point";
    for (const std::string& p : variedPaths) h += ',' + p;
    h += ",controller,joint,status,time,rmsError,maxErrorAfter,settlingTime,torqueEnergy,"
         "chattering,maxTorque,message\n";
    return h;
}

void appendSweepRows(std::string& out, const SweepRun& r) {
    const bool refused = !r.refusal.empty();
    const char* status = refused                                  ? "refused"
                         : r.result.status == RunStatus::Diverged ? "diverged"
                         : r.result.status == RunStatus::Finished ? "finished"
                                                                  : "partial";
    for (int j = 0; j < 2; ++j) {
        out += std::to_string(r.run);
        out += ',';
        out += std::to_string(r.point);
        for (const double v : r.values) {
            out += ',';
            appendNumber(out, v, kForm);
        }
        out += ',';
        out += toString(r.controller);
        out += ',';
        out += std::to_string(j + 1);
        out += ',';
        out += status;
        out += ',';
        if (!refused) {
            const JointMetrics& m = r.result.joints[j];
            appendNumber(out, r.result.time, kForm);
            out += ',';
            appendNumber(out, m.rmsError, kForm);
            out += ',';
            appendOptional(out, m.maxErrorAfter);
            out += ',';
            appendOptional(out, m.settlingTime);
            out += ',';
            appendNumber(out, m.torqueEnergy, kForm);
            out += ',';
            appendNumber(out, m.chattering, kForm);
            out += ',';
            appendNumber(out, m.maxTorque, kForm);
            out += ',';
            appendCsvCell(out, r.result.message);
        } else {
            out += ",,,,,,,";
            appendCsvCell(out, r.refusal);
        }
        out += '\n';
    }
}

}  // namespace sa::io
