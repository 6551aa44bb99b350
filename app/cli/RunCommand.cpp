// `slidingarm run SCENARIO`: one run, trajectory.csv and metrics.json, a summary.
#include <QCommandLineParser>
#include <QDir>

#include <cstdio>
#include <vector>

#include "cli/CommandLine.h"
#include "cli/CommandOutputs.h"
#include "cli/Commands.h"
#include "cli/MetricsJson.h"
#include "control/ControllerRegistry.h"
#include "io/TrajectoryCsv.h"
#include "plot/PlotExport.h"
#include "plot/PlotSamples.h"
#include "run/ExitCodes.h"
#include "run/RunReport.h"

namespace sa::cli {

namespace {

void printSummary(const RunResult& r, const QString& dir, const QString& csvName,
                  const QString& metricsName) {
    const Scenario& s = r.scenario;
    std::printf("  controller %s, plant %s, %g s at %g Hz, %ld of %ld steps: %s\n",
                toString(s.control.controller.kind).data(), toString(s.plant.kind).data(),
                s.loop.duration, s.loop.rate, r.steps, r.totalSteps, statusName(r));
    if (!r.message.empty()) std::printf("  %s\n", r.message.c_str());
    if (!r.durationNote.empty()) std::printf("  note: %s\n", r.durationNote.c_str());
    if (!r.lateNote.empty()) std::printf("  max|e| late: n/a, %s\n", r.lateNote.c_str());
    if (!r.settleNote.empty()) std::printf("  settle: n/a, %s\n", r.settleNote.c_str());
    std::printf("\n  %s\n", metricsHeader(10).c_str());
    for (int j = 0; j < 2; ++j)
        std::printf("  %s\n", metricsRow(std::string(toString(s.control.controller.kind)), 10,
                                         j + 1, r.joints[j])
                                  .c_str());
    std::printf("\n  max|e| late: for t >= %g s; settle: last time |e| > %g rad\n",
                s.loop.settleWindow, s.loop.settleTolerance);
    const ControllerKind law = s.control.controller.kind;
    if (!controllerEntry(law).reads(sectionsOf<&ControlParams::nftsmc>()))
        std::printf(
            "  finite-time bound (eqs. 21-23): none for %s, which does not use the "
            "nftsmc surface\n",
            std::string(toString(law)).c_str());
    for (int j = 0; j < 2 && controllerEntry(law).reads(sectionsOf<&ControlParams::nftsmc>());
         ++j) {
        const FiniteTimeBound& b = r.bounds[j];
        if (b.finite)
            std::printf("  finite-time bound of the nftsmc surface, joint %d: tc <= %.4g s\n",
                        j + 1, b.tc);
        else
            std::printf("  finite-time bound of the nftsmc surface, joint %d: none (%s)\n", j + 1,
                        b.note.c_str());
    }
    std::printf("\n  wrote %s (%ld rows) and %s\n", qPrintable(QDir(dir).filePath(csvName)),
                r.steps, qPrintable(QDir(dir).filePath(metricsName)));
}

}  // namespace

std::optional<int> parseRun(const QStringList& args, RunRequest& out) {
    QCommandLineParser& p = out.parser;
    p.setApplicationDescription(QStringLiteral(
        "Runs one scenario headless and writes DIR/trajectory.csv (one row per control step, "
        "full precision) and DIR/metrics.json (every metric per joint, the finite-time bound, "
        "the status and the scenario as run).\n"
        "SCENARIO is a JSON file or a preset as :name (see slidingarm presets).\n"
        "Exit codes: 0 finished, 1 output not written, 2 bad input, 3 diverged (what was "
        "recorded until then is still written), 130/143 interrupted by SIGINT/SIGTERM "
        "(nothing written unless --keep-partial)."));
    addScenarioAndOut(p, QStringLiteral("e.g. :paper-sine"));
    addScenarioOptions(p, true);
    p.addOption({QStringLiteral("keep-partial"),
                 QStringLiteral("When interrupted (SIGINT, SIGTERM), writes what was computed as "
                                "DIR/trajectory.partial.csv and DIR/metrics.partial.json "
                                "(status \"partial\"); by default an interrupted run writes "
                                "nothing.")});
    p.addOption({QStringLiteral("plots"),
                 QStringLiteral("Also draws the charts as PNG and SVG into DIR."),
                 QStringLiteral("DIR")});
    if (const auto code = parseOrExit(p, args, "run")) return *code;
    if (p.positionalArguments().size() != 1) {
        printError(QStringLiteral("run: expects one SCENARIO (see slidingarm run --help)"));
        return kExitBadInput;
    }
    out.spec = p.positionalArguments().front();
    try {
        out.file = loadWithOverrides(out.spec, p);
    } catch (const io::ScenarioError& e) {
        printError(QString::fromStdString(e.what()));
        return kExitBadInput;
    }
    return std::nullopt;
}

int runCommand(const QStringList& args) {
    RunRequest request;
    if (const auto code = parseRun(args, request)) return *code;
    const QCommandLineParser& p = request.parser;
    const QString& spec = request.spec;
    const io::ScenarioFile& file = request.file;

    CommandOutputs out(spec, outputDirectory(p, spec), p.isSet(QStringLiteral("keep-partial")));
    out.watchInterrupts();  // before the CSV's temporary file exists
    QString error;
    if (!out.makeDirectory(&error)) return out.failed(error);
    io::TrajectoryCsvWriter csv(QDir(out.dir()).filePath(QStringLiteral("trajectory.csv")));
    if (!csv.open(&error)) return out.failed(error);
    const bool plots = p.isSet(QStringLiteral("plots"));
    std::printf("slidingarm run %s\n", qPrintable(spec));
    std::fflush(stdout);  // a caller sees the run has started (tests send signals then)
    // For the charts only what they draw: bounded memory, however long the run.
    ui::PlotSamples plotted(file.scenario.loop.duration);
    const RunResult r = simulate(
        file.scenario,
        [&](const Sample& s) {
            csv.add(s);
            if (plots) plotted.add(s);
        },
        out.stop());
    out.workDone(r.interruptedBy);

    const QString cut = QStringLiteral("%1 (%2 of %3 steps)")
                            .arg(QString::fromStdString(r.message))
                            .arg(r.steps)
                            .arg(r.totalSteps);
    if (out.writesNothing()) {
        csv.discard();  // its temporary file goes; files of an earlier run stay as they were
        return out.nothingWritten(cut, QStringLiteral(" (--keep-partial keeps what was computed)"));
    }
    // The CSV and the metrics are one result: both replace the old pair, or neither does.
    const QString csvName = out.name(QStringLiteral("trajectory.csv"));
    const QString metricsName = out.name(QStringLiteral("metrics.json"));
    if (!csv.stageAs(out.files(), out.path(QStringLiteral("trajectory.csv")), &error) ||
        !out.stage(QStringLiteral("metrics.json"), metricsJson(r, spec, file.description), &error))
        return out.failed(error);
    if (!out.commit()) return kExitFailure;
    printSummary(r, out.dir(), csvName, metricsName);
    if (out.partial())
        return out.wrotePartial(cut, QStringLiteral("wrote %1 and %2").arg(csvName, metricsName));
    if (plots && !ui::writePlots(plotted.samples(), p.value(QStringLiteral("plots")), &error))
        return out.failed(QStringLiteral("--plots: ") + error);
    if (r.status == RunStatus::Diverged) {
        printError(QStringLiteral("%1: %2").arg(spec, QString::fromStdString(r.message)));
        return kExitDiverged;
    }
    return kExitOk;
}

}  // namespace sa::cli
