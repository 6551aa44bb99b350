// `slidingarm sweep SCENARIO --vary FIELD=FROM:TO:N ... | --monte-carlo N --spread ...`:
// robustness maps, every listed controller at every point, metrics only.
#include <QCommandLineParser>
#include <QDir>
#include <QFile>

#include <algorithm>
#include <cstdio>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cli/CommandLine.h"
#include "cli/CommandOutputs.h"
#include "cli/Commands.h"
#include "cli/ProgressLine.h"
#include "cli/SweepFiles.h"
#include "cli/SweepPlanOptions.h"
#include "cli/SweepReport.h"
#include "io/StreamedFile.h"
#include "io/SweepCsv.h"
#include "run/ExitCodes.h"
#include "run/ParallelRunner.h"

namespace sa::cli {

namespace {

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

void addOptions(QCommandLineParser& p) {
    p.setApplicationDescription(
        QStringLiteral("Runs every listed controller over a grid or random draws of scenario "
                       "fields; writes DIR/sweep.csv (one row per run and joint) and "
                       "DIR/sweep.json."));
    addScenarioAndOut(p, QStringLiteral("see slidingarm presets"));
    addControllersOption(p);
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
}

// What is done with the sweep once its files are there: --spec and --plots.
struct Report {
    std::optional<Spec> spec;
    QString plots;
    [[nodiscard]] bool wanted() const { return spec || !plots.isEmpty(); }
    [[nodiscard]] int of(const QString& dir) const {
        return wanted() ? sweepReport(dir, spec, plots) : kExitOk;
    }
};

// --spec and --plots; false after printing why --spec is refused.
bool readReport(const QCommandLineParser& p, Report& report) {
    report.plots = p.value(QStringLiteral("plots"));
    if (!p.isSet(QStringLiteral("spec"))) return true;
    report.spec.emplace();
    const QString text = p.value(QStringLiteral("spec"));
    if (const auto why = parseSpec(text.toStdString(), *report.spec)) {
        printError(QStringLiteral("command line: ") +
                   optionError("--spec", text, QString::fromStdString(*why)));
        return false;
    }
    return true;
}

// `sweep --report DIR` and `sweep --merge`, which run nothing: their exit code, or none
// for a sweep to run.
std::optional<int> runNothing(const QCommandLineParser& p, const Report& report) {
    if (p.isSet(QStringLiteral("report"))) {
        if (const auto code =
                refuseUnused(p, QStringLiteral("--report DIR"), {"report", "spec", "plots"},
                             QStringLiteral("--spec and --plots")))
            return *code;
        if (!p.positionalArguments().isEmpty() || !report.wanted()) {
            printError(
                QStringLiteral("sweep --report DIR: takes --spec and/or --plots, and no "
                               "SCENARIO or --merge"));
            return kExitBadInput;
        }
        return report.of(p.value(QStringLiteral("report")));
    }
    if (p.isSet(QStringLiteral("merge"))) {
        if (const auto code =
                refuseUnused(p, QStringLiteral("--merge"), {"merge", "out", "spec", "plots"},
                             QStringLiteral("shard folders, --out, --spec and --plots")))
            return *code;
        const int code = sweepMerge(p);
        return code != kExitOk ? code : report.of(p.value(QStringLiteral("out")));
    }
    return std::nullopt;
}

// The sweep the command line asks for.
struct SweepJob {
    QString source, dir;
    SweepPlan plan;
    std::size_t jobs = 0;
    RunRange range;
    bool resume = false;
};

// The plan, its shard and where it writes; false after printing what is refused.
bool readJob(const QCommandLineParser& p, SweepJob& job) {
    if (p.positionalArguments().size() != 1) {
        printError(QStringLiteral("sweep: expects one SCENARIO (see slidingarm sweep --help)"));
        return false;
    }
    job.source = p.positionalArguments().front();
    if (!readControllers(p, job.plan.controllers) || !readJobs(p, job.jobs)) return false;
    try {
        job.plan.base = loadWithOverrides(job.source, p).scenario;
    } catch (const io::ScenarioError& e) {
        printError(QString::fromStdString(e.what()));
        return false;
    }
    QString error;
    std::optional<QString> refusal = readSweepPlan(p, job.plan);
    if (!refusal) refusal = durationGivenTwice(p, job.plan);
    if (refusal) {
        printError(QStringLiteral("command line: ") + *refusal);
        return false;
    }
    const auto range = readShard(p, job.plan, &error);
    if (!range) {
        printError(QStringLiteral("command line: ") + error);
        return false;
    }
    job.range = *range;
    job.resume = p.isSet(QStringLiteral("resume"));
    if (job.resume && p.isSet(QStringLiteral("out"))) {
        printError(QStringLiteral("command line: --resume DIR writes to DIR; drop --out"));
        return false;
    }
    job.dir = job.resume ? p.value(QStringLiteral("resume")) : outputDirectory(p, job.source);
    return true;
}

void printStart(const QCommandLineParser& p, const SweepJob& job) {
    const SweepPlan& plan = job.plan;
    std::printf("slidingarm sweep %s: %zu points x %zu controllers = %zu runs",
                qPrintable(job.source), plan.pointCount(), plan.controllers.size(),
                plan.runCount());
    if (p.isSet(QStringLiteral("shard")))
        std::printf(" (shard %s: runs %zu to %zu)", qPrintable(p.value(QStringLiteral("shard"))),
                    job.range.begin, job.range.end);
    std::printf(", %zu threads\n", threadCount(job.jobs, job.range.end - job.range.begin));
    std::fflush(stdout);
}

// The runs of the job from `begin` into csv and tally, a progress line on the terminal.
// The runs done, and the wall time.
std::pair<std::size_t, double> runInto(const QCommandLineParser& p, const SweepJob& job,
                                       std::size_t begin, const StopToken& stop,
                                       io::StreamedFile& csv, StatusTally& tally) {
    ProgressLine progress(p);
    const std::size_t total = job.range.end - begin;
    std::size_t fresh = 0;
    std::string rows;
    runSweep(job.plan, begin, job.range.end, job.jobs, stop, [&](std::span<const SweepRun> chunk) {
        rows.clear();
        for (const SweepRun& r : chunk) {
            io::appendSweepRows(rows, r);
            tally[r.controller].add(io::sweepStatus(r));
        }
        csv.append(rows);
        fresh += chunk.size();
        const double s = progress.seconds();
        const double rate = s > 0 ? static_cast<double>(fresh) / s : 0.0;
        const double left = rate > 0 ? static_cast<double>(total - fresh) / rate : 0.0;
        progress.update(fresh == total, "sweep: %zu of %zu runs, %.0f runs/s, %.0f s left", fresh,
                        total, rate, left);
    });
    progress.end();
    return {fresh, progress.seconds()};
}

}  // namespace

int sweepCommand(const QStringList& args) {
    QCommandLineParser p;
    addOptions(p);
    if (const auto code =
            parseOrExit(p, args, "sweep", {QStringLiteral("vary"), QStringLiteral("spread")}))
        return *code;
    Report report;
    if (!readReport(p, report)) return kExitBadInput;
    if (const auto code = runNothing(p, report)) return *code;
    SweepJob job;
    if (!readJob(p, job)) return kExitBadInput;
    const SweepPlan& plan = job.plan;
    const RunRange& range = job.range;

    CommandOutputs out(job.source, job.dir, p.isSet(QStringLiteral("keep-partial")));
    out.watchInterrupts();
    printStart(p, job);
    QString error;
    io::StreamedFile csv(QDir(job.dir).filePath(QStringLiteral("sweep.csv")));
    if (!csv.open(&error)) return out.failed(error);
    csv.append(io::sweepCsvHeader(plan.variedPaths()));
    StatusTally tally;
    for (const ControllerKind k : plan.controllers) tally[k];
    std::size_t resumed = 0;
    if (job.resume) {
        const auto kept = carryOver(job.dir, plan, job.source, range, csv, tally);
        if (!kept) return kExitBadInput;
        resumed = *kept;
        std::printf("resuming after %zu runs done\n", resumed);
    }
    const auto [fresh, wall] = runInto(p, job, range.begin + resumed, out.stop(), csv, tally);
    out.workDone();
    const std::size_t done = resumed + fresh;

    if (out.writesNothing()) {
        csv.discard();
        return out.nothingWritten(QStringLiteral("%1 after %2 of %3 runs")
                                      .arg(out.interruption())
                                      .arg(done)
                                      .arg(range.end - range.begin),
                                  QStringLiteral(" (--keep-partial keeps what was done)"));
    }
    if (!csv.stageAs(out.files(), out.path(QStringLiteral("sweep.csv")), &error) ||
        !out.stage(QStringLiteral("sweep.json"),
                   sweepJson(plan, job.source, range, done, wall, tally), &error))
        return out.failed(error);
    if (!out.commit()) return kExitFailure;
    if (job.resume && !out.partial()) {
        QFile::remove(QDir(job.dir).filePath("sweep.partial.csv"));
        QFile::remove(QDir(job.dir).filePath("sweep.partial.json"));
    }
    for (const auto& [k, t] : tally)
        std::printf("  %-10s %zu finished, %zu diverged, %zu refused\n", toString(k).data(),
                    t.finished, t.diverged, t.refused);
    const QString stem = out.path(QStringLiteral("sweep"));
    std::printf("%zu runs in %.2f s (%.0f runs/s); wrote %s.csv and %s.json\n", done, wall,
                wall > 0 ? static_cast<double>(fresh) / wall : 0.0, qPrintable(stem),
                qPrintable(stem));
    if (out.partial())
        return out.wrotePartial(
            out.interruption(),
            QStringLiteral("wrote %1.csv and %1.json").arg(out.name(QStringLiteral("sweep"))));
    return report.of(job.dir);
}

}  // namespace sa::cli
