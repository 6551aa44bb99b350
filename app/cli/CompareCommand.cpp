// `slidingarm compare SCENARIO`: every controller on the same scenario, in parallel,
// as a Table I-style table (paper, Table I: RMS error per joint).
#include <QCommandLineParser>
#include <QDir>

#include <algorithm>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "cli/CommandLine.h"
#include "cli/CommandOutputs.h"
#include "cli/Commands.h"
#include "cli/MetricsJson.h"
#include "io/CsvCell.h"
#include "params/Number.h"
#include "run/ExitCodes.h"
#include "run/ParallelRunner.h"
#include "run/RunReport.h"

namespace sa::cli {

namespace {

// One scenario per controller, run on every core (run/ParallelRunner.h).
std::vector<RunResult> runAll(const Scenario& base, const std::vector<ControllerKind>& kinds,
                              const StopToken& stop) {
    std::vector<Scenario> scenarios(kinds.size(), base);
    for (std::size_t i = 0; i < kinds.size(); ++i) scenarios[i].control.controller.kind = kinds[i];
    return sa::runAll(scenarios, 0, stop);
}

// A run an interruption kept from starting.
bool notRun(const RunResult& r) {
    return r.interruptedBy != 0 && r.steps == 0;
}

std::string csvField(const std::string& text) {
    std::string out;
    io::appendCsvCell(out, text);
    return out;
}

QByteArray comparisonCsv(const std::vector<RunResult>& rs) {
    std::string out =
        "controller,joint,status,rmsError,maxErrorAfter,settlingTime,chattering,maxTorque,"
        "torqueEnergy,note,steadyRms,iae\n";
    for (const RunResult& r : rs)
        for (int j = 0; j < 2; ++j) {
            const JointMetrics& m = r.joints[j];
            out += toString(r.scenario.control.controller.kind);
            if (notRun(r)) {  // empty cells, not zeros that would read as a perfect run
                out += ',' + std::to_string(j + 1) + ",not-run,,,,,,,,,\n";
                continue;
            }
            out += ',' + std::to_string(j + 1) + ',' + statusName(r);
            // An empty cell, with the reason in `note`, where a figure does not exist.
            for (const std::optional<double> v :
                 {std::optional(m.rmsError), m.maxErrorAfter, m.settlingTime,
                  std::optional(m.chattering), std::optional(m.maxTorque),
                  std::optional(m.torqueEnergy)}) {
                out += ',';
                if (v) appendNumber(out, *v, NumberForm::Shortest);
            }
            out += ',' + csvField(runNote(r));
            // Appended after the note, so that the earlier columns read as they always did.
            for (const std::optional<double> v : {m.steadyRms, std::optional(m.iae)}) {
                out += ',';
                if (v) appendNumber(out, *v, NumberForm::Shortest);
            }
            out += '\n';
        }
    return QByteArray::fromStdString(out);
}

QByteArray comparisonMarkdown(const std::vector<RunResult>& rs, const QString& spec) {
    const Scenario& s = rs.front().scenario;
    std::string out =
        "Comparison of `" + spec.toStdString() + "`: plant " + std::string(toString(s.plant.kind));
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  ", %g s at %g Hz, uncertainty %g %%, disturbance x%g; max|e| for t >= %g s, "
                  "settling band %g rad.\n\n",
                  s.loop.duration, s.loop.rate, s.uncertainty.percent, s.disturbance.amplitude,
                  s.loop.settleWindow, s.loop.settleTolerance);
    out += buf;
    out +=
        "| controller | joint | RMS e (rad) | steady RMS e (rad) | max abs e late (rad) | "
        "settling (s) | IAE (rad·s) | chattering (N·m/s) | max abs τ (N·m) | ∫τ² dt (N²·m²·s) "
        "| status |\n"
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
    for (const RunResult& r : rs)
        for (int j = 0; j < 2; ++j) {
            const JointMetrics& m = r.joints[j];
            if (notRun(r)) {
                std::snprintf(buf, sizeof buf,
                              "| %s | %d | – | – | – | – | – | – | – | – | not run |\n",
                              toString(r.scenario.control.controller.kind).data(), j + 1);
                out += buf;
                continue;
            }
            char late[32] = "n/a", settle[32] = "n/a", steady[32] = "n/a";
            if (m.maxErrorAfter) std::snprintf(late, sizeof late, "%.4f", *m.maxErrorAfter);
            if (m.settlingTime) std::snprintf(settle, sizeof settle, "%.3f", *m.settlingTime);
            if (m.steadyRms) std::snprintf(steady, sizeof steady, "%.3e", *m.steadyRms);
            std::snprintf(buf, sizeof buf,
                          "| %s | %d | %.4f | %s | %s | %s | %.4g | %.4g | %.4g | %.4g | %s |\n",
                          toString(r.scenario.control.controller.kind).data(), j + 1, m.rmsError,
                          steady, late, settle, m.iae, m.chattering, m.maxTorque, m.torqueEnergy,
                          statusName(r));
            out += buf;
        }
    bool first = true;
    for (const RunResult& r : rs)
        if (const std::string note = runNote(r); !note.empty() && !notRun(r)) {
            out += first ? "\nn/a: " : "";
            out += (first ? "" : "; ") + std::string(toString(r.scenario.control.controller.kind)) +
                   ": " + note;
            first = false;
        }
    if (!first) out += ".\n";
    return QByteArray::fromStdString(out);
}

}  // namespace

int compareCommand(const QStringList& args) {
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Runs every controller (or the listed ones) on the same scenario, the same plant, "
        "disturbance and initial state, in parallel across the cores, prints a Table I-style "
        "table and writes DIR/comparison.csv and DIR/comparison.md.\n"
        "Exit codes: 0 all finished, 1 output not written, 2 bad input, 3 a run diverged "
        "(the table is still written), 130/143 interrupted by SIGINT/SIGTERM (nothing "
        "written unless --keep-partial)."));
    addScenarioAndOut(p, QStringLiteral("e.g. :paper-table1"));
    p.addOption(
        {QStringLiteral("controllers"),
         QStringLiteral("Comma-separated controllers (default: all: %1).").arg(controllerList()),
         QStringLiteral("a,b,...")});
    addScenarioOptions(p, false);
    p.addOption({QStringLiteral("keep-partial"),
                 QStringLiteral("When interrupted (SIGINT, SIGTERM), writes the table of what was "
                                "computed as DIR/comparison.partial.csv and .md (status "
                                "\"partial\" for the runs cut short); by default nothing.")});
    if (const auto code = parseOrExit(p, args, "compare")) return *code;
    if (p.positionalArguments().size() != 1) {
        printError(QStringLiteral("compare: expects one SCENARIO (see slidingarm compare --help)"));
        return kExitBadInput;
    }
    const QString spec = p.positionalArguments().front();

    std::vector<ControllerKind> kinds;
    if (!readControllers(p, kinds)) return kExitBadInput;
    io::ScenarioFile file;
    try {
        file = loadWithOverrides(spec, p);
    } catch (const io::ScenarioError& e) {
        printError(QString::fromStdString(e.what()));
        return kExitBadInput;
    }

    CommandOutputs out(spec, outputDirectory(p, spec), p.isSet(QStringLiteral("keep-partial")));
    out.watchInterrupts();  // before the first line, which tells a caller the runs started
    const Scenario& s = file.scenario;
    std::printf("slidingarm compare %s: plant %s, %g s at %g Hz, %zu controllers\n\n",
                qPrintable(spec), toString(s.plant.kind).data(), s.loop.duration, s.loop.rate,
                kinds.size());
    if (const std::string note = s.loop.roundingNote(); !note.empty())
        std::printf("note: %s\n\n", note.c_str());
    std::fflush(stdout);
    const std::vector<RunResult> rs = runAll(file.scenario, kinds, out.stop());
    out.workDone();
    if (out.writesNothing())
        return out.nothingWritten(out.interruption(),
                                  QStringLiteral(" (--keep-partial keeps what was computed)"));
    QString error;
    if (!out.stage(QStringLiteral("comparison.csv"), comparisonCsv(rs), &error) ||
        !out.stage(QStringLiteral("comparison.md"), comparisonMarkdown(rs, spec), &error))
        return out.failed(error);
    if (!out.commit()) return kExitFailure;

    std::printf("%s\n", metricsHeader(10).c_str());
    bool diverged = false;
    for (const RunResult& r : rs) {
        for (int j = 0; j < 2; ++j)
            std::printf("%s\n",
                        metricsRow(std::string(toString(r.scenario.control.controller.kind)), 10,
                                   j + 1, r.joints[j])
                            .c_str());
        if (r.status == RunStatus::Diverged) {
            diverged = true;
            std::printf("%10s diverged: %s\n", "", r.message.c_str());
        } else if (r.interruptedBy != 0) {
            std::printf("%10s partial: %s\n", "", r.message.c_str());
        }
    }
    std::printf("\nwrote %s and %s\n", qPrintable(out.path(QStringLiteral("comparison.csv"))),
                qPrintable(out.path(QStringLiteral("comparison.md"))));
    for (const RunResult& r : rs)
        if (r.status == RunStatus::Diverged)
            printError(QStringLiteral("%1: %2 %3")
                           .arg(spec,
                                QString::fromUtf8(toString(r.scenario.control.controller.kind)),
                                QString::fromStdString(r.message)));
    if (out.partial())
        return out.wrotePartial(out.interruption(),
                                QStringLiteral("wrote %1 and %2")
                                    .arg(out.name(QStringLiteral("comparison.csv")),
                                         out.name(QStringLiteral("comparison.md"))));
    return diverged ? kExitDiverged : kExitOk;
}

}  // namespace sa::cli
