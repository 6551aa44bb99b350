#include "cli/TuneOutput.h"

#include "cli/CommandOutputs.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <cerrno>

#include "io/AtomicFile.h"
#include "io/JsonWriter.h"
#include "io/ScenarioIo.h"
#include "io/StagedFiles.h"
#include "run/Interrupt.h"

namespace sa::cli {

namespace {

// The tables, in the order staged; the record comes last.
const QStringList kTables{QStringLiteral("tuning.csv"), QStringLiteral("convergence.csv"),
                          QStringLiteral("convergence.svg"), QStringLiteral("fair-table.csv"),
                          QStringLiteral("fair-table.md")};
const QString kRecord = QStringLiteral("tune.json"), kTuned = QStringLiteral("tuned");

QString named(const QString& name, bool partial) {
    return partial ? CommandOutputs::partialName(name) : name;
}

QString tunedFile(ControllerKind k, bool partial) {
    return named(kTuned, partial) + '/' + QString::fromUtf8(toString(k).data()) + ".json";
}

QByteArray tunedJson(const TunedLaw& l, const TuneRun& run) {
    QString description =
        QStringLiteral("%1 tuned by slidingarm tune %2: %3, budget %4")
            .arg(QString::fromUtf8(toString(l.result.controller).data()), run.spec,
                 QString::fromUtf8(toString(run.settings.objective).data()),
                 QString::fromStdString(run.budgetText));
    if (run.interruptedBy != 0) {
        const QString signal = QString::fromUtf8(signalName(run.interruptedBy));
        description += l.result.interruptedBy != 0
                           ? QStringLiteral(
                                 "; partial: the best of %1 evaluations before %2 stopped the "
                                 "search")
                                 .arg(l.result.evaluations.size())
                                 .arg(signal)
                           : QStringLiteral("; partial: from a tune interrupted by %1").arg(signal);
    }
    return io::scenarioToJson(l.tuned, description);
}

// What was run and what was written: the next tune in DIR reads "files".
QByteArray recordJson(const std::vector<TunedLaw>& laws, const TuneRun& run, double seconds,
                      const QStringList& files) {
    const TuneSettings& st = run.settings;
    io::JsonWriter w;
    w.beginObject();
    w.key("slidingarm");
    w.value(SLIDINGARM_VERSION);
    w.key("scenario");
    w.value(run.spec.toStdString());
    w.key("status");
    w.value(run.interruptedBy != 0 ? "partial" : "finished");
    if (run.interruptedBy != 0) {
        w.key("interruptedBy");
        w.value(signalName(run.interruptedBy));
    }
    w.key("objective");
    w.value(toString(st.objective));
    w.key("aggregate");
    w.value(toString(st.aggregate));
    w.key("budget");
    w.value(run.budgetText);
    w.key("evaluations");
    w.value(static_cast<double>(st.evaluations));
    w.key("seed");
    w.value(std::to_string(st.seed));  // a string: 64 bits do not fit a double
    w.key("fullRuns");
    w.value(!st.stopOverBudget);
    if (st.convergenceWindow > 0) {
        w.key("convergenceWindow");
        w.value(static_cast<double>(st.convergenceWindow));
        w.key("convergenceTolerance");
        w.value(st.convergenceTolerance);
    }
    w.key("train");
    w.value(run.trainText);
    w.key("validate");
    w.value(run.validateText);
    w.key("laws");
    w.beginArray();
    for (const ControllerKind k : run.controllers) {
        const auto l = std::find_if(laws.begin(), laws.end(),
                                    [k](const TunedLaw& t) { return t.result.controller == k; });
        w.beginObject();
        w.key("controller");
        w.value(toString(k));
        w.key("search");
        w.value(l == laws.end()                ? "not started"
                : l->result.interruptedBy != 0 ? "interrupted"
                                               : "finished");
        if (l != laws.end()) {
            w.key("evaluations");
            w.value(static_cast<double>(l->result.evaluations.size()));
            w.key("converged");
            w.value(l->result.converged);
            w.key("budgetMet");
            w.value(l->result.budgetMet(st.budgets));
            w.key("tuned");
            if (l->result.best)
                w.value(tunedFile(k, run.interruptedBy != 0).toStdString());
            else
                w.null();
        }
        w.endObject();
    }
    w.endArray();
    w.key("seconds");
    w.value(seconds);
    w.key("files");
    w.beginArray();
    for (const QString& f : files) w.value(f.toStdString());
    w.endArray();
    w.endObject();
    return w.bytes();
}

}  // namespace

TuneOutput::TuneOutput(CommandOutputs& out, std::vector<ControllerKind> kinds)
    : out_(out), kinds_(std::move(kinds)) {}

bool TuneOutput::prepare(QString* error) {
    if (!out_.makeDirectory(error)) {
        out_.abandon();  // mkpath may have made the first few
        return false;
    }
    const bool ok = check(error);
    if (!ok) out_.abandon();
    return ok;
}

bool TuneOutput::check(QString* error) const {
    if (!io::checkWritable(out_.dir(), error)) return false;
    const QDir out(out_.dir());
    for (const bool partial : {false, true}) {
        if (partial && !out_.keepsPartial()) break;
        const QFileInfo tuned(out.filePath(named(kTuned, partial)));
        if (tuned.exists() && !tuned.isDir()) {
            if (error) *error = tuned.filePath() + QStringLiteral(": not a directory");
            return false;
        }
        if (tuned.exists() && !io::checkWritable(tuned.filePath(), error)) return false;
        QStringList files = kTables;
        files << kRecord;
        for (QString& f : files) f = named(f, partial);
        for (const ControllerKind k : kinds_) files << tunedFile(k, partial);
        for (const QString& f : files)
            if (QFileInfo(out.filePath(f)).isDir()) {
                if (error)
                    *error = out.filePath(f) + QStringLiteral(": ") + io::systemError(EISDIR);
                return false;
            }
    }
    return true;
}

QStringList TuneOutput::tunedFilesListed(bool partial) const {
    QFile f(QDir(out_.dir()).filePath(named(kRecord, partial)));
    if (!f.open(QIODevice::ReadOnly)) return {};
    const QString folder = named(kTuned, partial) + '/';
    QStringList listed;
    // Only a tuned file by its plain name: a record edited by hand cannot reach further.
    for (const QJsonValue& v : QJsonDocument::fromJson(f.readAll())["files"].toArray()) {
        const QString name = v.toString();
        const QString file = name.mid(folder.size());
        if (name.startsWith(folder) && file.endsWith(QStringLiteral(".json")) &&
            !file.contains('/') && !file.startsWith('.'))
            listed << name;
    }
    return listed;
}

bool TuneOutput::write(const std::vector<TunedLaw>& laws, const TuneRun& run, double seconds,
                       QStringList* written, QString* error) {
    const bool partial = out_.partial();
    const QDir out(out_.dir());
    io::StagedFiles& files = out_.files();  // the whole result replaces the last one together
    QStringList names;
    for (const TunedLaw& l : laws) {
        if (!l.result.best) continue;
        names << tunedFile(l.result.controller, partial);
        if (!files.stage(out.filePath(names.back()), tunedJson(l, run), error)) return false;
    }
    for (const QString& stale : tunedFilesListed(partial))
        if (!names.contains(stale)) files.remove(out.filePath(stale));
    const QByteArray tables[] = {tuningCsv(laws, run), convergenceCsv(laws, run),
                                 convergenceSvg(laws, run), fairTableCsv(laws, run),
                                 fairTableMarkdown(laws, run)};
    for (qsizetype i = 0; i < kTables.size(); ++i) {
        names << named(kTables[i], partial);
        if (!files.stage(out.filePath(names.back()), tables[i], error)) return false;
    }
    names << named(kRecord, partial);
    if (!files.stage(out.filePath(names.back()), recordJson(laws, run, seconds, names), error) ||
        !files.commit(error))
        return false;
    if (written) *written = names;
    return true;
}

}  // namespace sa::cli
