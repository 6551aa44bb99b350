// `slidingarm tune SCENARIO --budget ...`: every listed controller tuned by the same
// optimizer, under the same budget, over the same training scenarios, then compared
// on scenarios the tuner never saw (docs/cli.md).
#include <QCommandLineParser>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "cli/CommandLine.h"
#include "cli/CommandOutputs.h"
#include "cli/Commands.h"
#include "cli/ProgressLine.h"
#include "cli/TuneFiles.h"
#include "cli/TuneOutput.h"
#include "run/ExitCodes.h"
#include "run/ParallelRunner.h"

namespace sa::cli {

namespace {

const QString kObjective = QStringLiteral("objective"), kBudget = QStringLiteral("budget"),
              kTrain = QStringLiteral("train"), kValidate = QStringLiteral("validate"),
              kEvals = QStringLiteral("evals"), kSeed = QStringLiteral("seed"),
              kJobs = QStringLiteral("jobs"), kAggregate = QStringLiteral("aggregate"),
              kConverge = QStringLiteral("converge"), kFullRuns = QStringLiteral("full-runs");

// --converge W[,TOL]: a window of W ≥ 1 evaluations, a relative tolerance TOL ≥ 0.
bool readConvergence(const QCommandLineParser& p, TuneSettings& s) {
    if (!p.isSet(kConverge)) return true;
    const QString text = p.value(kConverge);
    const QStringList parts = text.split(',');
    bool ok = parts.size() <= 2;
    const qulonglong window = ok ? parts[0].trimmed().toULongLong(&ok) : 0;
    if (!ok || window < 1 || window > 1000000)
        return refuseOption(
            kConverge, text,
            QStringLiteral("must be W[,TOL]: W a whole number of evaluations in [1, "
                           "1000000], TOL a relative tolerance >= 0"));
    double tolerance = s.convergenceTolerance;
    if (parts.size() == 2) {
        tolerance = parts[1].trimmed().toDouble(&ok);
        if (!ok || !(tolerance >= 0.0) || !std::isfinite(tolerance))
            return refuseOption(kConverge, text,
                                QStringLiteral("the tolerance TOL must be a finite number >= 0"));
    }
    s.convergenceWindow = window;
    s.convergenceTolerance = tolerance;
    return true;
}

bool readSettings(const QCommandLineParser& p, TuneSettings& s, std::string& budgetText) {
    if (p.isSet(kObjective) && !parseObjective(p.value(kObjective).toStdString(), s.objective))
        return refuseOption(kObjective, p.value(kObjective),
                            QStringLiteral("must be rms, steadyRms, iae or itae"));
    if (p.isSet(kAggregate) && !parseAggregate(p.value(kAggregate).toStdString(), s.aggregate))
        return refuseOption(kAggregate, p.value(kAggregate), QStringLiteral("must be mean or max"));
    if (!p.isSet(kBudget))
        return refuseOption(
            kBudget, QString(),
            QStringLiteral("is required, e.g. --budget 'chattering<=20,maxTorque<=25'"));
    budgetText = p.value(kBudget).toStdString();
    std::string error;
    const auto budgets = parseBudgets(budgetText, &error);
    if (!budgets) return refuseOption(kBudget, p.value(kBudget), QString::fromStdString(error));
    s.budgets = *budgets;
    qulonglong evals = s.evaluations, seed = s.seed;
    if (!readWholeNumber(p, kEvals, 1, 1000000, evals) ||
        !readWholeNumber(p, kSeed, 0, 18446744073709551615ULL, seed) || !readJobs(p, s.jobs))
        return false;
    s.evaluations = evals;
    s.seed = seed;
    s.stopOverBudget = !p.isSet(kFullRuns);
    return readConvergence(p, s);
}

// The scenarios of a set made from base; false after printing which one is refused. A
// gain the tuning searches for one of the laws is refused in a set: every point of the
// search, and the hand-tuned and tuned figures, set it, so the set's values would go
// unused.
bool readSet(const QCommandLineParser& p, const QString& option, std::string_view fallback,
             const Scenario& base, const std::vector<ControllerKind>& kinds, std::string& text,
             std::vector<SetPoint>& points, std::vector<Scenario>& scenarios) {
    text = p.isSet(option) ? p.value(option).toStdString() : std::string(fallback);
    std::string error;
    auto set = readScenarioSet(text, base, kinds, &error, &points);
    if (!set)
        return refuseOption(option, QString::fromStdString(text), QString::fromStdString(error));
    scenarios = std::move(*set);
    return true;
}

// "1 s each" or "0.5 to 2 s": how long the runs of a set are.
std::string durations(const std::vector<Scenario>& set) {
    const auto [lo, hi] = std::minmax_element(
        set.begin(), set.end(),
        [](const Scenario& a, const Scenario& b) { return a.loop.duration < b.loop.duration; });
    char buf[64];
    if (lo->loop.duration == hi->loop.duration)
        std::snprintf(buf, sizeof buf, "%g s each", lo->loop.duration);
    else
        std::snprintf(buf, sizeof buf, "%g to %g s", lo->loop.duration, hi->loop.duration);
    return buf;
}

Scenario withGains(const Scenario& base, const TuneResult& r, const std::vector<double>& gains) {
    Scenario s = base;
    s.control.controller.kind = r.controller;
    applyGains(s, r.box, gains);
    return s;
}

// The figures of law k over a set, with the gains searched set as in `gains` (the other
// fields as each scenario of the set has them, as in the search); none when a signal cut
// the runs short.
std::optional<SetFigures> figuresOf(const std::vector<Scenario>& set, const Scenario& gains,
                                    ControllerKind k, const TuneSettings& st,
                                    const StopToken& stop) {
    const std::vector<TunedGain> box = searchBox(k);
    std::vector<double> values;
    for (const TunedGain& g : box) values.push_back(g.field.get(gains));
    std::vector<Scenario> runs = set;
    for (Scenario& s : runs) {
        s.control.controller.kind = k;
        applyGains(s, box, values);
    }
    const std::vector<RunResult> results = runAll(runs, st.jobs, stop);
    for (const RunResult& r : results)
        if (r.interruptedBy != 0) return std::nullopt;
    return summarize(results, st.objective, st.aggregate);
}

// Where a signal stopped the tune: "during ctc (12 evaluations); not started: smc, sta".
QString interruption(const std::vector<TunedLaw>& laws, const std::vector<ControllerKind>& kinds) {
    QString out;
    if (laws.empty()) {
        out = QStringLiteral("before the first law");
    } else {
        const TunedLaw& last = laws.back();
        const QString name = QString::fromUtf8(toString(last.result.controller).data());
        const bool cut = last.result.interruptedBy != 0 || !last.handTraining ||
                         !last.handValidation || (last.result.best && !last.tunedValidation);
        out = cut ? QStringLiteral("during %1 (%2 evaluations)")
                        .arg(name)
                        .arg(last.result.evaluations.size())
                  : QStringLiteral("after %1").arg(name);
    }
    QStringList rest;
    for (std::size_t i = laws.size(); i < kinds.size(); ++i)
        rest << QString::fromUtf8(toString(kinds[i]).data());
    if (!rest.isEmpty()) out += QStringLiteral("; not started: ") + rest.join(QStringLiteral(", "));
    return out;
}

}  // namespace

int tuneCommand(const QStringList& args) {
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Tunes every listed controller's gains with the same optimizer (NLopt GN_ISRES, then "
        "LN_COBYLA), the same number of evaluations, the same seed, budget and scenarios, "
        "and writes DIR/tuned/NAME.json, DIR/tuning.csv, DIR/convergence.csv and .svg, "
        "DIR/fair-table.md and .csv, DIR/tune.json.\n"
        "Exit codes: 0 every law met the budget, 1 output not written, 2 bad input, 4 some "
        "law met the budget at no evaluated point (its closest point is written), 130/143 "
        "interrupted by SIGINT/SIGTERM (nothing written unless --keep-partial)."));
    addScenarioAndOut(p, QStringLiteral("e.g. :paper-table1"));
    addControllersOption(p);
    p.addOption(
        {kObjective,
         QStringLiteral(
             "rms (default), steadyRms (the RMS error after loop.settleWindow), iae or itae."),
         QStringLiteral("O")});
    p.addOption({kBudget,
                 QStringLiteral("Required: limits on every joint of every training scenario, "
                                "e.g. 'chattering<=20,maxTorque<=25' (chattering, maxTorque, "
                                "torqueEnergy)."),
                 QStringLiteral("B")});
    p.addOption({kTrain,
                 QStringLiteral("Training scenarios (default '%1'); see docs/cli.md.")
                     .arg(QString::fromUtf8(kDefaultTrainingSet.data())),
                 QStringLiteral("SET")});
    p.addOption({kValidate,
                 QStringLiteral("Validation scenarios (default '%1').")
                     .arg(QString::fromUtf8(kDefaultValidationSet.data())),
                 QStringLiteral("SET")});
    p.addOption({kEvals, QStringLiteral("Evaluations per controller (default 2000)."),
                 QStringLiteral("N")});
    p.addOption(
        {kSeed, QStringLiteral("Seed of the global search (default 1)."), QStringLiteral("S")});
    p.addOption({kJobs, QStringLiteral("Threads (default 0: one per core)."), QStringLiteral("J")});
    p.addOption({kAggregate, QStringLiteral("mean (default) or max over the training scenarios."),
                 QStringLiteral("A")});
    p.addOption({kConverge,
                 QStringLiteral("Each phase of the search ends once the best objective meeting "
                                "the budget improved by no more than TOL (relative, default "
                                "0.001) over the last W evaluations; see docs/cli.md."),
                 QStringLiteral("W[,TOL]")});
    p.addOption(
        {kFullRuns, QStringLiteral("Every run of the search to its end; by default a run stops at "
                                   "the step its efforts prove a budget broken.")});
    p.addOption({QStringLiteral("quiet"), QStringLiteral("No progress line on the terminal.")});
    p.addOption({QStringLiteral("keep-partial"),
                 QStringLiteral("When interrupted (SIGINT, SIGTERM), writes the best points so "
                                "far under names marked partial (DIR/fair-table.partial.md, "
                                "tune.partial.json, tuned.partial/NAME.json, ...); by default "
                                "nothing.")});
    addScenarioOptions(p, false);
    if (const auto code = parseOrExit(p, args, "tune")) return *code;
    if (p.positionalArguments().size() != 1) {
        printError(QStringLiteral("tune: expects one SCENARIO (see slidingarm tune --help)"));
        return kExitBadInput;
    }
    TuneRun run;
    run.spec = p.positionalArguments().front();
    std::vector<ControllerKind>& kinds = run.controllers;
    if (!readControllers(p, kinds) || !readSettings(p, run.settings, run.budgetText))
        return kExitBadInput;
    try {
        run.base = loadWithOverrides(run.spec, p).scenario;
    } catch (const io::ScenarioError& e) {
        printError(QString::fromStdString(e.what()));
        return kExitBadInput;
    }
    std::vector<Scenario> training, validation;
    if (!readSet(p, kTrain, kDefaultTrainingSet, run.base, kinds, run.trainText, run.training,
                 training) ||
        !readSet(p, kValidate, kDefaultValidationSet, run.base, kinds, run.validateText,
                 run.validation, validation))
        return kExitBadInput;
    const TuneSettings& st = run.settings;
    // The steady RMS exists only for a run that reaches loop.settleWindow.
    if (st.objective == TuneObjective::SteadyRms)
        for (const std::vector<Scenario>* set : {&training, &validation})
            for (const Scenario& s : *set)
                if (static_cast<double>(s.loop.stepCount()) / s.loop.rate <= s.loop.settleWindow) {
                    printError(QStringLiteral("command line: --objective steadyRms needs every "
                                              "scenario to run past loop.settleWindow = %1 s; "
                                              "one ends at %2 s")
                                   .arg(s.loop.settleWindow)
                                   .arg(static_cast<double>(s.loop.stepCount()) / s.loop.rate));
                    return kExitBadInput;
                }
    // Whatever can stop the writing is looked at before the search, which may take hours.
    CommandOutputs out(run.spec, outputDirectory(p, run.spec),
                       p.isSet(QStringLiteral("keep-partial")));
    TuneOutput output(out, kinds);
    QString error;
    if (!output.prepare(&error)) return out.failed(error);

    out.watchInterrupts();
    std::printf(
        "slidingarm tune %s: %zu controllers x %zu evaluations x %zu training scenarios "
        "(%s), %zu validation scenarios (%s), %zu threads\n",
        qPrintable(run.spec), kinds.size(), st.evaluations, training.size(),
        durations(training).c_str(), validation.size(), durations(validation).c_str(),
        threadCount(st.jobs, training.size()));
    std::fflush(stdout);
    ProgressLine progress(p);
    std::vector<TunedLaw> laws;
    for (const ControllerKind k : kinds) {
        if (out.stop().requested()) break;
        TunedLaw law;
        Scenario hand = run.base;
        hand.control.controller.kind = k;
        law.handTraining = figuresOf(training, hand, k, st, out.stop());
        law.handValidation = figuresOf(validation, hand, k, st, out.stop());
        law.result = tune(
            k, training, st,
            [&](const PointEvaluation& last, const PointEvaluation& best) {
                progress.update(last.index + 1 >= st.evaluations,
                                "tune %-9s %5zu/%zu evaluations, best %s %.6g%s",
                                std::string(toString(k)).c_str(), last.index + 1, st.evaluations,
                                std::string(toString(st.objective)).c_str(),
                                best.status == PointStatus::Ran ? best.objective : NAN,
                                best.feasible(st.budgets) ? "" : " (budget not met yet)");
            },
            out.stop());
        progress.end();
        law.tuned =
            law.result.best ? withGains(run.base, law.result, law.result.best->gains) : hand;
        if (law.result.best)
            law.tunedValidation = figuresOf(validation, law.tuned, k, st, out.stop());
        const TuneResult& r = law.result;
        std::printf("  %-10s %zu evaluations%s, ", std::string(toString(k)).c_str(),
                    r.evaluations.size(),
                    r.interruptedBy != 0 ? " (interrupted)"
                    : r.converged        ? " (converged)"
                                         : "");
        if (!r.best)
            std::printf("%s\n",
                        r.evaluations.empty() ? "no point evaluated" : "no point ran to its end");
        else
            std::printf("best %s %.6g at evaluation %zu%s: %s\n",
                        std::string(toString(st.objective)).c_str(), r.best->objective,
                        r.best->index, r.budgetMet(st.budgets) ? "" : " (budget NOT met)",
                        gainsText(law, law.tuned, false).c_str());
        std::fflush(stdout);
        laws.push_back(std::move(law));
    }
    run.interruptedBy = out.stop().reason();
    out.workDone(run.interruptedBy);
    const double wall = progress.seconds();

    std::size_t evaluated = 0;
    for (const TunedLaw& l : laws) evaluated += l.result.evaluations.size();
    if (out.writesNothing() || (out.partial() && evaluated == 0))
        return out.nothingWritten(
            out.interruption() + ' ' +
                (evaluated == 0 ? QStringLiteral("before the first evaluation")
                                : interruption(laws, kinds)),
            evaluated == 0 ? QString()
                           : QStringLiteral(" (--keep-partial keeps the best points so far)"));
    QStringList written;
    if (!output.write(laws, run, wall, &written, &error)) return out.failed(error);
    // What the line names was written: the two main tables and each tuned file.
    QStringList shown = written.filter(QStringLiteral("fair-table")).filter(QStringLiteral(".md"));
    shown << written.filter(QStringLiteral("tuning")) << written.filter(QStringLiteral("/"));
    std::size_t finished = 0;
    for (const TunedLaw& l : laws) finished += l.result.interruptedBy == 0 ? 1 : 0;
    if (run.interruptedBy != 0)
        std::printf("%zu of %zu controllers tuned in %.1f s, then interrupted; ", finished,
                    kinds.size(), wall);
    else
        std::printf("%zu controllers tuned in %.1f s; ", finished, wall);
    std::printf("wrote %s (%s)\n", qPrintable(out.dir()),
                qPrintable(shown.join(QStringLiteral(", "))));
    if (out.partial())
        return out.wrotePartial(
            out.interruption() + ' ' + interruption(laws, kinds),
            QStringLiteral("wrote the best points so far as a partial result (%1)")
                .arg(written.back()));
    bool unmet = false;
    for (const TunedLaw& l : laws)
        if (!l.result.budgetMet(st.budgets)) {
            unmet = true;
            printError(QStringLiteral("%1: %2 met the budget %3 at none of its %4 evaluated "
                                      "points; wrote the closest one")
                           .arg(run.spec, QString::fromUtf8(toString(l.result.controller).data()),
                                QString::fromStdString(run.budgetText))
                           .arg(l.result.evaluations.size()));
        }
    return unmet ? kExitBudgetUnmet : kExitOk;
}

}  // namespace sa::cli
