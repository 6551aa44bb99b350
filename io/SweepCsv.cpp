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

// The columns between status and message: the run's end time, then the metric table.
constexpr std::size_t kResultColumns = 1;  // time

std::size_t metricColumns() {
    return kResultColumns + metricTable().size() + 1;  // + message
}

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
    h += ",controller,joint,status,time";
    for (const MetricInfo& m : metricTable()) (h += ',') += m.name;
    h += ",message\n";
    return h;
}

const char* sweepStatus(const SweepRun& r) {
    return !r.refusal.empty()                       ? "refused"
           : r.result.status == RunStatus::Diverged ? "diverged"
           : r.result.status == RunStatus::Finished ? "finished"
                                                    : "partial";
}

void appendSweepRows(std::string& out, const SweepRun& r) {
    const bool refused = !r.refusal.empty();
    const char* status = sweepStatus(r);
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
            for (const MetricInfo& metric : metricTable()) {
                appendOptional(out, metric.get(m));
                out += ',';
            }
            appendCsvCell(out, r.result.message);
        } else {
            out.append(metricColumns() - 1, ',');
            appendCsvCell(out, r.refusal);
        }
        out += '\n';
    }
}

SweepRow sweepRow(const SweepRun& r, int joint) {
    SweepRow row;
    row.run = r.run;
    row.point = r.point;
    row.values = r.values;
    row.controller = r.controller;
    row.joint = joint;
    row.status = sweepStatus(r);
    if (!r.refusal.empty()) {
        row.message = r.refusal;
        return row;
    }
    row.runStatus = r.result.status;
    row.time = r.result.time;
    // Only what sweep.csv holds: the metrics of the table.
    for (const MetricInfo& metric : metricTable())
        if (const std::optional<double> v = metric.get(r.result.joints[joint - 1]))
            metric.set(row.metrics, *v);
    row.message = r.result.message;
    return row;
}

bool SweepCsvReader::start(QIODevice& dev, QString* error) {
    dev_ = &dev;
    line_ = 1;
    varied_.clear();
    text_ = dev.readLine();
    const std::vector<std::string> head = cellsOf(text_.toStdString());
    // run, point, the varied paths, controller, joint, status, then the metric columns
    const std::size_t fixed = 5 + metricColumns();
    bool ok =
        text_.endsWith('\n') && head.size() >= fixed && head[0] == "run" && head[1] == "point";
    const std::size_t k = ok ? head.size() - fixed : 0;
    ok = ok && head[2 + k] == "controller" && head[3 + k] == "joint" && head[4 + k] == "status";
    ok = ok && head[5 + k] == "time" && head.back() == "message";
    for (std::size_t i = 0; ok && i < metricTable().size(); ++i)
        ok = head[5 + k + kResultColumns + i] == metricTable()[i].name;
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
    text_ = dev_->readLine();
    const auto bad = [&](const char* why) {
        *error = QStringLiteral("line %1: %2").arg(line_).arg(QString::fromUtf8(why));
        return false;
    };
    // A row is whole only with its line break: without it the file was cut in the row.
    if (!text_.endsWith('\n')) return bad("a row cut short (no line break at its end)");
    const std::vector<std::string> c =
        cellsOf(std::string_view(text_.constData(), static_cast<std::size_t>(text_.size())));
    const std::size_t k = varied_.size();
    if (c.size() != 5 + k + metricColumns()) return bad("not as many cells as the header");
    if (!countOf(c[0], row.run) || !countOf(c[1], row.point))
        return bad("a run or point that is not a whole number");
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
    if (!numberOf(c[m], row.time)) return bad("a time that is not a number");
    for (std::size_t i = 0; i < metricTable().size(); ++i) {
        const MetricInfo& metric = metricTable()[i];
        const std::string& cell = c[m + kResultColumns + i];
        if (metric.optional && cell.empty()) continue;
        double v = 0.0;
        if (!numberOf(cell, v)) {
            *error = QStringLiteral("line %1: a %2 that is not a number")
                         .arg(line_)
                         .arg(QString::fromUtf8(metric.name.data(),
                                                static_cast<qsizetype>(metric.name.size())));
            return false;
        }
        metric.set(row.metrics, v);
    }
    return true;
}

bool SweepRunReader::start(QIODevice& dev, QString* error) {
    next_ = range_.firstRun;
    if (!rows_.start(dev, error)) return false;
    if (rows_.variedPaths() != range_.variedPaths) {
        std::string expected;
        for (const std::string& p : range_.variedPaths)
            expected += (expected.empty() ? "" : ", ") + p;
        *error = QStringLiteral("line 1: varied fields other than the sweep's (%1)")
                     .arg(QString::fromStdString(expected.empty() ? "none" : expected));
        return false;
    }
    return true;
}

bool SweepRunReader::next(SweepRunRows& run, QString* error) {
    error->clear();
    const auto bad = [&](long line, const QString& why) {
        *error = QStringLiteral("line %1: %2").arg(line).arg(why);
        return false;
    };
    const auto due = [](std::size_t r, int joint) {
        return QStringLiteral("run %1 joint %2").arg(r).arg(joint);
    };
    const std::size_t r = next_;
    if (!rows_.next(run.joint1, error)) {
        if (!error->isEmpty() || r >= range_.endRun) return false;
        return bad(rows_.line() + 1,
                   QStringLiteral("the end of the file where %1 was due").arg(due(r, 1)));
    }
    const SweepRow& a = run.joint1;
    const QString found = due(a.run, a.joint);
    if (r >= range_.endRun)
        return bad(
            rows_.line(),
            r == range_.firstRun
                ? QStringLiteral("%1 where the file must hold no run").arg(found)
                : QStringLiteral("%1 where the file must end, after run %2").arg(found).arg(r - 1));
    if (a.run != r || a.joint != 1)
        return bad(rows_.line(), QStringLiteral("%1 where %2 was due").arg(found, due(r, 1)));
    const std::size_t n = range_.controllers.size();
    const ControllerKind k = range_.controllers[r % n];
    if (a.point != r / n || a.controller != k)
        return bad(rows_.line(), QStringLiteral("run %1 is %2 at point %3; the sweep's run %1 is "
                                                "%4 at point %5")
                                     .arg(r)
                                     .arg(QString::fromUtf8(toString(a.controller).data()))
                                     .arg(a.point)
                                     .arg(QString::fromUtf8(toString(k).data()))
                                     .arg(r / n));
    if (range_.values && a.values != range_.values(a.point))
        return bad(
            rows_.line(),
            QStringLiteral("point %1 has other varied values than the sweep's").arg(a.point));
    if (a.status == "partial")
        return bad(rows_.line(), QStringLiteral("run %1 was cut short (status partial); a sweep "
                                                "keeps whole runs only")
                                     .arg(r));
    run.text = rows_.rowText();
    if (!rows_.next(run.joint2, error)) {
        if (!error->isEmpty()) return false;
        return bad(rows_.line() + 1,
                   QStringLiteral("the end of the file where %1 was due").arg(due(r, 2)));
    }
    const SweepRow& b = run.joint2;
    if (b.run != r || b.joint != 2)
        return bad(rows_.line(),
                   QStringLiteral("%1 where %2 was due").arg(due(b.run, b.joint), due(r, 2)));
    if (b.point != a.point || b.values != a.values || b.controller != a.controller ||
        b.status != a.status || b.time != a.time || b.message != a.message)
        return bad(rows_.line(), QStringLiteral("run %1's joint 2 row differs from its joint 1 row "
                                                "in point, values, controller, status, time or "
                                                "message")
                                     .arg(r));
    run.text += rows_.rowText();
    ++next_;
    return true;
}

}  // namespace sa::io
