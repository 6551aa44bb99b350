// `slidingarm sweep SCENARIO --vary FIELD=FROM:TO:N ... | --monte-carlo N --spread ...`:
// robustness maps, every listed controller at every point, metrics only.
#include <QCommandLineParser>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cli/CommandLine.h"
#include "cli/Commands.h"
#include "cli/SweepFiles.h"
#include "cli/SweepPlanOptions.h"
#include "cli/SweepReport.h"
#include "io/JsonWriter.h"
#include "io/ScenarioJson.h"
#include "io/StagedFiles.h"
#include "io/StreamedFile.h"
#include "io/SweepCsv.h"
#include "run/ExitCodes.h"
#include "run/Interrupt.h"
#include "run/ParallelRunner.h"

namespace sa::cli {

namespace {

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

// --merge and --report take only the options in `takes`: any other would be ignored.
std::optional<int> refuseUnused(const QCommandLineParser& p, const QString& mode,
                                const QStringList& takes, const QString& takesText) {
    QStringList unused;
    for (const QString& name : p.optionNames())
        if (!takes.contains(name) && !unused.contains("--" + name)) unused << "--" + name;
    if (unused.isEmpty()) return std::nullopt;
    printError(QStringLiteral("sweep %1: does not take %2 (it takes %3)")
                   .arg(mode, unused.join(QStringLiteral(", ")), takesText));
    return kExitBadInput;
}

// --duration sets loop.duration, as a --vary or --spread of it would: which one counts
// would be a guess.
std::optional<QString> durationGivenTwice(const QCommandLineParser& p, const SweepPlan& plan) {
    if (!p.isSet(QStringLiteral("duration"))) return std::nullopt;
    const auto both = [&](const char* option, const QString& spec) {
        return QStringLiteral(
                   "%1 = %2 and --duration = %3 both set loop.duration; give one of "
                   "them")
            .arg(QString::fromUtf8(option), QString::fromStdString(shownValue(spec)),
                 QString::fromStdString(shownValue(p.value(QStringLiteral("duration")))));
    };
    // One axis per --vary and one spread per --spread, in the order given.
    for (std::size_t i = 0; i < plan.grid.size(); ++i)
        if (plan.grid[i].field.path == "loop.duration")
            return both("--vary", p.values(QStringLiteral("vary")).at(static_cast<qsizetype>(i)));
    for (std::size_t i = 0; i < plan.spreads.size(); ++i)
        if (plan.spreads[i].field.path == "loop.duration")
            return both("--spread",
                        p.values(QStringLiteral("spread")).at(static_cast<qsizetype>(i)));
    return std::nullopt;
}

// `--resume DIR`: carries the runs the interrupted sweep in DIR kept over into csv and
// tally, every row read and checked as merge checks a shard's. The number of runs carried,
// or none after printing why not: a damaged partial sweep is refused whole, since rows
// that parse may still have been changed.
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

// Points done of total, runs per second and the time left, on one terminal line.
class Progress {
  public:
    Progress(std::size_t total, bool show) : total_(total), show_(show) {}
    void update(std::size_t done) {
        if (!show_) return;
        const double s = seconds();
        const double rate = s > 0 ? static_cast<double>(done) / s : 0.0;
        const double left = rate > 0 ? static_cast<double>(total_ - done) / rate : 0.0;
        std::fprintf(stderr, "\rsweep: %zu of %zu runs, %.0f runs/s, %.0f s left   ", done, total_,
                     rate, left);
        std::fflush(stderr);
    }
    void end() {
        if (show_) std::fputs("\n", stderr);
    }
    [[nodiscard]] double seconds() const {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }

  private:
    std::size_t total_;
    bool show_;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace

int sweepCommand(const QStringList& args) {
    QCommandLineParser p;
    p.setApplicationDescription(
        QStringLiteral("Runs every listed controller over a grid or random draws of scenario "
                       "fields; writes DIR/sweep.csv (one row per run and joint) and "
                       "DIR/sweep.json."));
    p.addPositionalArgument(QStringLiteral("SCENARIO"),
                            QStringLiteral("Scenario file, or :preset (see slidingarm presets)."));
    p.addOption({QStringLiteral("out"),
                 QStringLiteral("Output directory (default: ./slidingarm-out/<scenario name>)."),
                 QStringLiteral("DIR")});
    p.addOption(
        {QStringLiteral("controllers"),
         QStringLiteral("Comma-separated controllers, or all (default): %1.").arg(controllerList()),
         QStringLiteral("a,b,...|all")});
    p.addOption({QStringLiteral("jobs"), QStringLiteral("Threads (default 0: one per core)."),
                 QStringLiteral("J")});
    p.addOption({QStringLiteral("quiet"), QStringLiteral("No progress line on the terminal.")});
    p.addOption({QStringLiteral("keep-partial"),
                 QStringLiteral("When interrupted, writes what was done as DIR/sweep.partial.csv "
                                "and .json; by default nothing.")});
    p.addOption({QStringLiteral("resume"),
                 QStringLiteral("Finishes the sweep interrupted in DIR (its sweep.partial.csv, "
                                "kept with --keep-partial); give the same plan again."),
                 QStringLiteral("DIR")});
    p.addOption({QStringLiteral("merge"),
                 QStringLiteral("Joins the sweep.csv of shard folders (the positional "
                                "arguments) into DIR/sweep.csv, in run order.")});
    p.addOption({QStringLiteral("spec"),
                 QStringLiteral("Counts, per controller, the runs that meet every bound on both "
                                "joints (rms, maxErrorAfter, settlingTime, torqueEnergy, "
                                "chattering, maxTorque; <= or >=) and writes the fraction with "
                                "its 95 % Clopper-Pearson interval to DIR/spec.csv and spec.md."),
                 QStringLiteral("'rms<=0.02,chattering<=50'")});
    p.addOption({QStringLiteral("plots"),
                 QStringLiteral("Also draws the figures as PNG and SVG into PLOTS: per metric a "
                                "heat map of every controller (2-D grid) or curves (1-D grid), "
                                "and with --spec the fraction meeting it."),
                 QStringLiteral("PLOTS")});
    p.addOption({QStringLiteral("report"),
                 QStringLiteral("Runs nothing: applies --spec and --plots to the finished sweep "
                                "in DIR."),
                 QStringLiteral("DIR")});
    addSweepPlanOptions(p);
    addScenarioOptions(p, false);
    if (const auto code =
            parseOrExit(p, args, "sweep", {QStringLiteral("vary"), QStringLiteral("spread")}))
        return *code;
    std::optional<Spec> spec;
    if (p.isSet(QStringLiteral("spec"))) {
        spec.emplace();
        const QString text = p.value(QStringLiteral("spec"));
        if (const auto why = parseSpec(text.toStdString(), *spec)) {
            printError(QStringLiteral("command line: ") +
                       optionError("--spec", text, QString::fromStdString(*why)));
            return kExitBadInput;
        }
    }
    const QString plots = p.value(QStringLiteral("plots"));
    const bool report = spec || !plots.isEmpty();
    if (p.isSet(QStringLiteral("report"))) {
        if (const auto code =
                refuseUnused(p, QStringLiteral("--report DIR"), {"report", "spec", "plots"},
                             QStringLiteral("--spec and --plots")))
            return *code;
        if (!p.positionalArguments().isEmpty() || !report) {
            printError(
                QStringLiteral("sweep --report DIR: takes --spec and/or --plots, and no "
                               "SCENARIO or --merge"));
            return kExitBadInput;
        }
        return sweepReport(p.value(QStringLiteral("report")), spec, plots);
    }
    if (p.isSet(QStringLiteral("merge"))) {
        if (const auto code =
                refuseUnused(p, QStringLiteral("--merge"), {"merge", "out", "spec", "plots"},
                             QStringLiteral("shard folders, --out, --spec and --plots")))
            return *code;
        const int code = sweepMerge(p);
        return code != kExitOk || !report
                   ? code
                   : sweepReport(p.value(QStringLiteral("out")), spec, plots);
    }
    if (p.positionalArguments().size() != 1) {
        printError(QStringLiteral("sweep: expects one SCENARIO (see slidingarm sweep --help)"));
        return kExitBadInput;
    }
    const QString source = p.positionalArguments().front();

    SweepPlan plan;
    if (!readControllers(p, plan.controllers)) return kExitBadInput;
    std::size_t jobs = 0;
    if (!readJobs(p, jobs)) return kExitBadInput;
    try {
        plan.base = loadWithOverrides(source, p).scenario;
    } catch (const io::ScenarioError& e) {
        printError(QString::fromStdString(e.what()));
        return kExitBadInput;
    }
    QString error;
    std::optional<QString> refusal = readSweepPlan(p, plan);
    if (!refusal) refusal = durationGivenTwice(p, plan);
    if (refusal) {
        printError(QStringLiteral("command line: ") + *refusal);
        return kExitBadInput;
    }
    const auto range = readShard(p, plan, &error);
    if (!range) {
        printError(QStringLiteral("command line: ") + error);
        return kExitBadInput;
    }
    const bool resume = p.isSet(QStringLiteral("resume"));
    if (resume && p.isSet(QStringLiteral("out"))) {
        printError(QStringLiteral("command line: --resume DIR writes to DIR; drop --out"));
        return kExitBadInput;
    }
    const QString dir = resume ? p.value(QStringLiteral("resume")) : outputDirectory(p, source);

    installInterruptHandlers();
    std::printf("slidingarm sweep %s: %zu points x %zu controllers = %zu runs", qPrintable(source),
                plan.pointCount(), plan.controllers.size(), plan.runCount());
    if (p.isSet(QStringLiteral("shard")))
        std::printf(" (shard %s: runs %zu to %zu)", qPrintable(p.value(QStringLiteral("shard"))),
                    range->begin, range->end);
    std::printf(", %zu threads\n", threadCount(jobs, range->end - range->begin));
    std::fflush(stdout);

    io::StreamedFile csv(QDir(dir).filePath(QStringLiteral("sweep.csv")));
    if (!csv.open(&error)) {
        printError(error);
        return kExitFailure;
    }
    const std::string header = io::sweepCsvHeader(plan.variedPaths());
    csv.append(header);
    StatusTally tally;
    for (const ControllerKind k : plan.controllers) tally[k];
    std::size_t begin = range->begin, resumed = 0;
    if (resume) {
        const auto kept = carryOver(dir, plan, source, *range, csv, tally);
        if (!kept) return kExitBadInput;
        resumed = *kept;
        begin += resumed;
        std::printf("resuming after %zu runs done\n", resumed);
    }
    Progress progress(range->end - range->begin - resumed,
                      ::isatty(STDERR_FILENO) && !p.isSet(QStringLiteral("quiet")));
    std::size_t done = resumed, fresh = 0;
    std::string rows;
    done += runSweep(plan, begin, range->end, jobs, [&](std::span<const SweepRun> chunk) {
        rows.clear();
        for (const SweepRun& r : chunk) {
            io::appendSweepRows(rows, r);
            StatusCount& t = tally[r.controller];
            if (!r.refusal.empty())
                ++t.refused;
            else if (r.result.status == RunStatus::Diverged)
                ++t.diverged;
            else
                ++t.finished;
        }
        csv.append(rows);
        fresh += chunk.size();
        progress.update(fresh);
    });
    progress.end();
    holdInterrupts();  // a signal from here on is noted: the files below come out whole
    const double wall = progress.seconds();

    const int signal = interruptSignal();
    if (signal != 0 && !p.isSet(QStringLiteral("keep-partial"))) {
        csv.discard();
        printError(QStringLiteral("%1: interrupted by %2 after %3 of %4 runs; nothing written "
                                  "(--keep-partial keeps what was done)")
                       .arg(source, QString::fromUtf8(signalName(signal)))
                       .arg(done)
                       .arg(range->end - range->begin));
        return interruptedExitCode(signal);
    }
    const QString stem = signal != 0 ? QStringLiteral("sweep.partial") : QStringLiteral("sweep");
    io::StagedFiles files;  // the .csv and the .json replace the old pair together
    if (!csv.stageAs(files, QDir(dir).filePath(stem + ".csv"), &error) ||
        !files.stage(QDir(dir).filePath(stem + ".json"),
                     sweepJson(plan, source, *range, done, wall, tally), &error) ||
        !files.commit(&error)) {
        printError(error);
        return kExitFailure;
    }
    if (resume && signal == 0) {
        QFile::remove(QDir(dir).filePath("sweep.partial.csv"));
        QFile::remove(QDir(dir).filePath("sweep.partial.json"));
    }
    for (const auto& [k, t] : tally)
        std::printf("  %-10s %zu finished, %zu diverged, %zu refused\n", toString(k).data(),
                    t.finished, t.diverged, t.refused);
    std::printf("%zu runs in %.2f s (%.0f runs/s); wrote %s.csv and %s.json\n", done, wall,
                wall > 0 ? static_cast<double>(fresh) / wall : 0.0,
                qPrintable(QDir(dir).filePath(stem)), qPrintable(QDir(dir).filePath(stem)));
    if (signal != 0) {
        printError(QStringLiteral("%1: interrupted by %2; wrote %3.csv and %3.json")
                       .arg(source, QString::fromUtf8(signalName(signal)), stem));
        return interruptedExitCode(signal);
    }
    return report ? sweepReport(dir, spec, plots) : kExitOk;
}

}  // namespace sa::cli
