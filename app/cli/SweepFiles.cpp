#include "cli/SweepFiles.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>

#include <cmath>
#include <string_view>

#include "cli/CommandLine.h"
#include "io/JsonWriter.h"
#include "io/ScenarioJson.h"
#include "io/StreamedFile.h"

namespace sa::cli {

bool readWholeFile(const QString& path, QByteArray& out, QString* error) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        *error = path + QStringLiteral(": ") + f.errorString();
        return false;
    }
    out = f.readAll();
    return true;
}

// value(), not operator[]: on a non-const object that would insert the missing keys.
const char* planDifference(const QJsonObject& a, const QJsonObject& b) {
    for (const char* key : {"grid", "monteCarlo", "scenario", "controllers", "runs"})
        if (a.value(key) != b.value(key)) return key;
    return nullptr;
}

bool readSweepRuns(const QString& path, io::SweepRunRange range,
                   const std::function<void(const io::SweepRunRows&)>& onRun, QString* error) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        *error = path + QStringLiteral(": ") + file.errorString();
        return false;
    }
    io::SweepRunReader reader(std::move(range));
    io::SweepRunRows run;
    if (reader.start(file, error)) {
        while (reader.next(run, error)) onRun(run);
        if (error->isEmpty()) return true;
    }
    *error = path + QStringLiteral(": ") + *error;
    return false;
}

void StatusCount::add(const std::string& status) {
    (status == "refused" ? refused : status == "diverged" ? diverged : finished)++;
}

QJsonObject statusJson(const StatusTally& tally) {
    QJsonObject o;
    for (const auto& [k, t] : tally)
        o[QString::fromUtf8(toString(k).data())] =
            QJsonObject{{"finished", static_cast<double>(t.finished)},
                        {"diverged", static_cast<double>(t.diverged)},
                        {"refused", static_cast<double>(t.refused)}};
    return o;
}

QByteArray sweepJson(const SweepPlan& plan, const QString& spec, RunRange range, std::size_t done,
                     double wall, const StatusTally& tally) {
    io::JsonWriter w;
    w.beginObject();
    w.key("slidingarm");
    w.value(SLIDINGARM_VERSION);
    w.key("source");
    w.value(spec.toStdString());
    w.key("controllers");
    w.beginArray();
    for (const ControllerKind k : plan.controllers) w.value(toString(k));
    w.endArray();
    if (plan.draws > 0) {
        w.key("monteCarlo");
        w.beginObject();
        w.key("draws");
        w.value(static_cast<double>(plan.draws));
        w.key("seed");
        w.value(std::to_string(plan.seed));  // a string: 64 bits do not fit a double
        w.key("spreads");
        w.beginArray();
        for (const SweepSpread& s : plan.spreads) {
            w.beginObject();
            w.key("field");
            w.value(s.field.path);
            w.key("base");
            w.value(s.field.get(plan.base));
            w.key("halfWidth");
            w.value(s.halfWidth);
            w.endObject();
        }
        w.endArray();
        w.endObject();
    } else {
        w.key("grid");
        w.beginArray();
        for (const SweepAxis& a : plan.grid) {
            w.beginObject();
            w.key("field");
            w.value(a.field.path);
            w.key("from");
            w.value(a.from);
            w.key("to");
            w.value(a.to);
            w.key("count");
            w.value(static_cast<double>(a.count));
            w.endObject();
        }
        w.endArray();
    }
    w.key("points");
    w.value(static_cast<double>(plan.pointCount()));
    w.key("runs");
    w.value(static_cast<double>(plan.runCount()));
    w.key("runsDone");
    w.value(static_cast<double>(done));
    w.key("firstRun");
    w.value(static_cast<double>(range.begin));
    w.key("endRun");
    w.value(static_cast<double>(range.end));
    w.key("wallSeconds");
    w.value(wall);
    w.key("status");
    w.beginObject();
    for (const auto& [k, t] : tally) {
        w.key(toString(k));
        w.beginObject();
        w.key("finished");
        w.value(static_cast<double>(t.finished));
        w.key("diverged");
        w.value(static_cast<double>(t.diverged));
        w.key("refused");
        w.value(static_cast<double>(t.refused));
        w.endObject();
    }
    w.endObject();
    w.key("scenario");
    w.beginObject();
    w.key("schema");
    w.value(io::kSchemaVersion);
    io::writeSections(w, plan.base);
    w.endObject();
    w.endObject();
    return w.bytes();
}

std::optional<std::size_t> carryOver(const QString& dir, const SweepPlan& plan,
                                     const QString& source, RunRange range, io::StreamedFile& csv,
                                     StatusTally& tally) {
    const QString keptRows = QDir(dir).filePath(QStringLiteral("sweep.partial.csv"));
    const QString keptMeta = QDir(dir).filePath(QStringLiteral("sweep.partial.json"));
    const QString damaged = QStringLiteral(
        "the partial sweep is damaged: remove sweep.partial.csv and sweep.partial.json to run "
        "it afresh");
    QByteArray metaKept;
    QString error;
    if (!QFileInfo::exists(keptRows)) {
        printError(keptRows + QStringLiteral(": no such file (nothing to resume)"));
        return std::nullopt;
    }
    if (!readWholeFile(keptMeta, metaKept, &error)) {
        printError(error + QStringLiteral(" (nothing to resume)"));
        return std::nullopt;
    }
    const QJsonObject kept = QJsonDocument::fromJson(metaKept).object();
    const QJsonObject now =
        QJsonDocument::fromJson(sweepJson(plan, source, range, 0, 0, tally)).object();
    if (planDifference(kept, now) || kept.value("firstRun") != now.value("firstRun") ||
        kept.value("endRun") != now.value("endRun")) {
        printError(QStringLiteral("%1: the interrupted sweep there had another plan, scenario "
                                  "or shard; give the same arguments again")
                       .arg(dir));
        return std::nullopt;
    }
    if (kept.value("slidingarm") != now.value("slidingarm")) {
        printError(
            QStringLiteral("%1: the interrupted sweep there was run by slidingarm %2, "
                           "this is %3; resume it with that version")
                .arg(dir, kept.value("slidingarm").toString(), QStringLiteral(SLIDINGARM_VERSION)));
        return std::nullopt;
    }
    const double runsKept = kept.value("runsDone").toDouble(-1);
    if (runsKept < 0 || runsKept != std::floor(runsKept) ||
        runsKept > static_cast<double>(range.end - range.begin)) {
        printError(keptMeta +
                   QStringLiteral(": no count of the runs done (runsDone) within the "
                                  "sweep's; ") +
                   damaged);
        return std::nullopt;
    }
    const io::SweepRunRange rows{plan.variedPaths(), plan.controllers, range.begin,
                                 range.begin + static_cast<std::size_t>(runsKept),
                                 [&plan](std::size_t point) { return plan.values(point); }};
    std::size_t carried = 0;
    const auto carry = [&](const io::SweepRunRows& run) {
        csv.append(
            std::string_view(run.text.constData(), static_cast<std::size_t>(run.text.size())));
        tally[run.joint1.controller].add(run.joint1.status);
        ++carried;
    };
    if (!readSweepRuns(keptRows, rows, carry, &error)) {
        printError(error + QStringLiteral("; ") + damaged);
        return std::nullopt;
    }
    return carried;
}

}  // namespace sa::cli
