#include "io/SweepCsv.h"

#include <QIODevice>

#include <charconv>

#include "io/CsvCell.h"
#include "params/Number.h"

namespace sa::io {

namespace {

constexpr NumberForm kForm = NumberForm::Shortest;

void appendOptional(std::string& out, const std::optional<double>& v) {
    if (v) appendNumber(out, *v, kForm);
}

constexpr const char* kMetricColumns[] = {"time",         "rmsError",   "maxErrorAfter",
                                          "settlingTime", "torqueEnergy", "chattering",
                                          "maxTorque",    "message"};

// The cells of one CSV line (RFC 4180 quoting), without its line break.
std::vector<std::string> cellsOf(std::string_view line) {
    std::vector<std::string> cells(1);
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (quoted) {
            if (c != '"')
                cells.back() += c;
            else if (i + 1 < line.size() && line[i + 1] == '"')
                cells.back() += line[++i];
            else
                quoted = false;
        } else if (c == '"') {
            quoted = true;
        } else if (c == ',') {
            cells.emplace_back();
        } else if (c != '\r' && c != '\n') {
            cells.back() += c;
        }
    }
    return cells;
}

bool numberOf(const std::string& cell, double& out) {
    const char* end = cell.data() + cell.size();
    const auto [at, ec] = std::from_chars(cell.data(), end, out);
    return ec == std::errc{} && at == end;
}

bool countOf(const std::string& cell, std::size_t& out) {
    const char* end = cell.data() + cell.size();
    const auto [at, ec] = std::from_chars(cell.data(), end, out);
    return ec == std::errc{} && at == end;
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

bool SweepCsvReader::start(QIODevice& dev, QString* error) {
    dev_ = &dev;
    line_ = 1;
    varied_.clear();
    const std::vector<std::string> head = cellsOf(dev.readLine().toStdString());
    // run, point, the varied paths, controller, joint, status, then the metric columns
    const std::size_t fixed = 5 + std::size(kMetricColumns);
    bool ok = head.size() >= fixed && head[0] == "run" && head[1] == "point";
    const std::size_t k = ok ? head.size() - fixed : 0;
    ok = ok && head[2 + k] == "controller" && head[3 + k] == "joint" && head[4 + k] == "status";
    for (std::size_t i = 0; ok && i < std::size(kMetricColumns); ++i)
        ok = head[5 + k + i] == kMetricColumns[i];
    if (!ok) {
        *error = QStringLiteral("line 1: not the header of a sweep.csv");
        return false;
    }
    varied_.assign(head.begin() + 2, head.begin() + 2 + static_cast<long>(k));
    return true;
}

bool SweepCsvReader::next(SweepRow& row, QString* error) {
    if (dev_ == nullptr || dev_->atEnd()) return false;
    ++line_;
    const std::vector<std::string> c = cellsOf(dev_->readLine().toStdString());
    const std::size_t k = varied_.size();
    const auto bad = [&](const char* why) {
        *error = QStringLiteral("line %1: %2").arg(line_).arg(QString::fromUtf8(why));
        return false;
    };
    if (c.size() != 5 + k + std::size(kMetricColumns)) return bad("not as many cells as the header");
    if (!countOf(c[0], row.run) || !countOf(c[1], row.point)) return bad("a run or point that is not a whole number");
    row.values.resize(k);
    for (std::size_t i = 0; i < k; ++i)
        if (!numberOf(c[2 + i], row.values[i])) return bad("a varied value that is not a number");
    if (!parseController(c[2 + k], row.controller)) return bad("an unknown controller");
    if (c[3 + k] != "1" && c[3 + k] != "2") return bad("a joint that is not 1 or 2");
    row.joint = c[3 + k] == "1" ? 1 : 2;
    row.status = c[4 + k];
    row.metrics = JointMetrics{};
    row.time = 0.0;
    row.message = c.back();
    if (row.status == "refused") {
        row.runStatus.reset();
        return true;
    }
    row.runStatus = row.status == "finished"   ? RunStatus::Finished
                    : row.status == "diverged" ? RunStatus::Diverged
                    : row.status == "partial"  ? RunStatus::Running
                                               : std::optional<RunStatus>{};
    if (!row.runStatus) return bad("an unknown status");
    const std::size_t m = 5 + k;
    double late = 0, settle = 0;
    JointMetrics& j = row.metrics;
    if (!numberOf(c[m], row.time) || !numberOf(c[m + 1], j.rmsError) ||
        !numberOf(c[m + 4], j.torqueEnergy) || !numberOf(c[m + 5], j.chattering) ||
        !numberOf(c[m + 6], j.maxTorque))
        return bad("a metric that is not a number");
    if (!c[m + 2].empty()) {
        if (!numberOf(c[m + 2], late)) return bad("a maxErrorAfter that is not a number");
        j.maxErrorAfter = late;
    }
    if (!c[m + 3].empty()) {
        if (!numberOf(c[m + 3], settle)) return bad("a settlingTime that is not a number");
        j.settlingTime = settle;
    }
    return true;
}

}  // namespace sa::io
