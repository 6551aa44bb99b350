// `slidingarm tune SCENARIO --budget ...`: every listed controller tuned by the same
// optimizer, under the same budget, over the same training scenarios, then compared
// on scenarios the tuner never saw (docs/cli.md).
#include <QCommandLineParser>
#include <QDir>

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "cli/CommandLine.h"
#include "cli/Commands.h"
#include "cli/ExitCodes.h"
#include "cli/TuneFiles.h"
#include "io/StagedFiles.h"
#include "run/Interrupt.h"
#include "run/ParallelRunner.h"

namespace sa::cli {

namespace {

const QString kObjective = QStringLiteral("objective"), kBudget = QStringLiteral("budget"),
              kTrain = QStringLiteral("train"), kValidate = QStringLiteral("validate"),
              kEvals = QStringLiteral("evals"), kSeed = QStringLiteral("seed"),
              kJobs = QStringLiteral("jobs"), kAggregate = QStringLiteral("aggregate");

// A refusal of option `name`, printed; always false.
bool refuse(const QString& name, const QString& value, const QString& why) {
    printError(QStringLiteral("command line: ") + optionError("--" + name, value, why));
    return false;
}

bool readSettings(const QCommandLineParser& p, TuneSettings& s, std::string& budgetText) {
    if (p.isSet(kObjective) && !parseObjective(p.value(kObjective).toStdString(), s.objective))
        return refuse(kObjective, p.value(kObjective), QStringLiteral("must be rms, iae or itae"));
    if (p.isSet(kAggregate) && !parseAggregate(p.value(kAggregate).toStdString(), s.aggregate))
        return refuse(kAggregate, p.value(kAggregate), QStringLiteral("must be mean or max"));
    if (!p.isSet(kBudget))
        return refuse(kBudget, QString(),
                      QStringLiteral("is required, e.g. --budget 'chattering<=20,maxTorque<=25'"));
    budgetText = p.value(kBudget).toStdString();
    std::string error;
    const auto budgets = parseBudgets(budgetText, &error);
    if (!budgets) return refuse(kBudget, p.value(kBudget), QString::fromStdString(error));
    s.budgets = *budgets;
    qulonglong evals = s.evaluations, seed = s.seed;
    if (!readWholeNumber(p, kEvals, 1, 1000000, evals) ||
        !readWholeNumber(p, kSeed, 0, 18446744073709551615ULL, seed) || !readJobs(p, s.jobs))
        return false;
    s.evaluations = evals;
    s.seed = seed;
    return true;
}

// The scenarios of a set made from base; false after printing which one is refused.
bool readSet(const QCommandLineParser& p, const QString& option, std::string_view fallback,
             const Scenario& base, std::string& text, std::vector<SetPoint>& points,
             std::vector<Scenario>& scenarios) {
    text = p.isSet(option) ? p.value(option).toStdString() : std::string(fallback);
    std::string error;
    auto set = parseScenarioSet(text, &error);
    if (!set) return refuse(option, QString::fromStdString(text), QString::fromStdString(error));
    points = std::move(*set);
    for (const SetPoint& point : points) {
        scenarios.push_back(point.applied(base));
        try {
            validate(scenarios.back());
        } catch (const ValidationError& e) {
            return refuse(option, QString::fromStdString(text),
                          QString::fromStdString(point.label() + " is refused: " + e.what()));
        }
    }
    return true;
}

// The progress line: the law, evaluations done, the best so far.
class Progress {
  public:
    Progress(bool show, std::size_t total) : show_(show), total_(total) {}
    void start(ControllerKind k) { name_ = toString(k); }
    void update(const PointEvaluation& last, const PointEvaluation& best, const TuneSettings& s) {
        if (!show_) return;
        const auto now = std::chrono::steady_clock::now();
        if (last.index + 1 < total_ && now - shown_ < std::chrono::milliseconds(100)) return;
        shown_ = now;
        std::fprintf(stderr, "\rtune %-9s %5zu/%zu evaluations, best %s %.6g%s   ",
                     std::string(name_).c_str(), last.index + 1, total_,
                     std::string(toString(s.objective)).c_str(), best.objective,
                     best.feasible(s.budgets) ? "" : " (budget not met yet)");
        std::fflush(stderr);
    }
    void end() {
        if (show_) std::fputs("\n", stderr);
    }

  private:
    bool show_;
    std::size_t total_;
    std::string_view name_;
    std::chrono::steady_clock::time_point shown_{};
};

Scenario withGains(const Scenario& base, const TuneResult& r, const std::vector<double>& gains) {
    Scenario s = base;
    s.control.controller.kind = r.controller;
    applyGains(s, r.box, gains);
    return s;
}

// The figures of law k with the gains of `gains` over a set; none when a signal cut the
// runs short.
std::optional<SetFigures> figuresOf(const std::vector<Scenario>& set, const Scenario& gains,
                                    ControllerKind k, const TuneSettings& st) {
    std::vector<Scenario> runs = set;
    for (Scenario& s : runs) {
        s.control = gains.control;
        s.control.controller.kind = k;
    }
    const std::vector<RunResult> results = runAll(runs, st.jobs);
    for (const RunResult& r : results)
        if (r.interruptedBy != 0) return std::nullopt;
    return summarize(results, st.objective, st.aggregate);
}

}  // namespace

int tuneCommand(const QStringList& args) {
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Tunes every listed controller's gains with the same optimizer (NLopt GN_ISRES, then "
        "LN_COBYLA), the same number of evaluations, the same seed, budget and scenarios, "
        "and writes DIR/tuned/NAME.json, DIR/tuning.csv, DIR/convergence.csv and .svg, "
        "DIR/fair-table.md and .csv.\n"
        "Exit codes: 0 every law met the budget, 1 output not written, 2 bad input, 4 some "
        "law met the budget at no evaluated point (its closest point is written), 130/143 "
        "interrupted (the best points so far are written)."));
    p.addPositionalArgument(QStringLiteral("SCENARIO"),
                            QStringLiteral("Scenario file, or :preset (e.g. :paper-table1)."));
    p.addOption({QStringLiteral("out"),
                 QStringLiteral("Output directory (default: ./slidingarm-out/<scenario name>)."),
                 QStringLiteral("DIR")});
    p.addOption(
        {QStringLiteral("controllers"),
         QStringLiteral("Comma-separated controllers, or all (default): %1.").arg(controllerList()),
         QStringLiteral("a,b,...|all")});
    p.addOption({kObjective, QStringLiteral("rms (default), iae or itae."), QStringLiteral("O")});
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
    p.addOption({QStringLiteral("quiet"), QStringLiteral("No progress line on the terminal.")});
    addScenarioOptions(p, false);
    if (const auto code = parseOrExit(p, args, "tune")) return *code;
    if (p.positionalArguments().size() != 1) {
        printError(QStringLiteral("tune: expects one SCENARIO (see slidingarm tune --help)"));
        return kExitBadInput;
    }
    TuneRun run;
    run.spec = p.positionalArguments().front();
    std::vector<ControllerKind> kinds;
    if (!readControllers(p, kinds) || !readSettings(p, run.settings, run.budgetText))
        return kExitBadInput;
    try {
        run.base = loadWithOverrides(run.spec, p).scenario;
    } catch (const io::ScenarioError& e) {
        printError(QString::fromStdString(e.what()));
        return kExitBadInput;
    }
    std::vector<Scenario> training, validation;
    if (!readSet(p, kTrain, kDefaultTrainingSet, run.base, run.trainText, run.training, training) ||
        !readSet(p, kValidate, kDefaultValidationSet, run.base, run.validateText, run.validation,
                 validation))
        return kExitBadInput;
    const TuneSettings& st = run.settings;
    const QString dir = outputDirectory(p, run.spec);

    installInterruptHandlers();
    std::printf(
        "slidingarm tune %s: %zu controllers x %zu evaluations x %zu training scenarios "
        "(%g s each), %zu validation scenarios, %zu threads\n",
        qPrintable(run.spec), kinds.size(), st.evaluations, training.size(), run.base.loop.duration,
        validation.size(), threadCount(st.jobs, training.size()));
    std::fflush(stdout);
    Progress progress(::isatty(STDERR_FILENO) && !p.isSet(QStringLiteral("quiet")), st.evaluations);
    const auto start = std::chrono::steady_clock::now();
    std::vector<TunedLaw> laws;
    for (const ControllerKind k : kinds) {
        if (interruptSignal() != 0) break;
        progress.start(k);
        TunedLaw law;
        Scenario hand = run.base;
        hand.control.controller.kind = k;
        law.handTraining = figuresOf(training, hand, k, st);
        law.handValidation = figuresOf(validation, hand, k, st);
        law.result =
            tune(k, training, st, [&](const PointEvaluation& last, const PointEvaluation& best) {
                progress.update(last, best, st);
            });
        progress.end();
        law.tuned =
            law.result.best ? withGains(run.base, law.result, law.result.best->gains) : hand;
        if (law.result.best) law.tunedValidation = figuresOf(validation, law.tuned, k, st);
        const TuneResult& r = law.result;
        std::printf("  %-10s %zu evaluations, ", std::string(toString(k)).c_str(),
                    r.evaluations.size());
        if (!r.best)
            std::printf("no point ran to its end\n");
        else
            std::printf("best %s %.6g at evaluation %zu%s: %s\n",
                        std::string(toString(st.objective)).c_str(), r.best->objective,
                        r.best->index, r.budgetMet(st.budgets) ? "" : " (budget NOT met)",
                        gainsText(law, law.tuned, false).c_str());
        std::fflush(stdout);
        laws.push_back(std::move(law));
    }
    run.interruptedBy = interruptSignal();
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    QString error;
    io::StagedFiles files;  // every output replaces the old result together
    const QDir out(dir);
    bool ok = true;
    for (const TunedLaw& l : laws)
        if (l.result.best) {
            const std::string name(toString(l.result.controller));
            const QString description =
                QStringLiteral("%1 tuned by slidingarm tune %2: %3, budget %4")
                    .arg(QString::fromStdString(name), run.spec,
                         QString::fromUtf8(toString(st.objective).data()),
                         QString::fromStdString(run.budgetText));
            ok = ok && files.stage(out.filePath("tuned/" + QString::fromStdString(name) + ".json"),
                                   io::scenarioToJson(l.tuned, description), &error);
        }
    ok = ok && files.stage(out.filePath("tuning.csv"), tuningCsv(laws, run), &error) &&
         files.stage(out.filePath("convergence.csv"), convergenceCsv(laws, run), &error) &&
         files.stage(out.filePath("convergence.svg"), convergenceSvg(laws, run), &error) &&
         files.stage(out.filePath("fair-table.csv"), fairTableCsv(laws, run), &error) &&
         files.stage(out.filePath("fair-table.md"), fairTableMarkdown(laws, run), &error) &&
         files.commit(&error);
    if (!ok) {
        printError(error);
        return kExitFailure;
    }
    std::printf("%zu controllers tuned in %.1f s; wrote %s (fair-table.md, tuning.csv, tuned/)\n",
                laws.size(), wall, qPrintable(dir));
    if (run.interruptedBy != 0) {
        printError(QStringLiteral("%1: interrupted by %2; wrote the best points so far")
                       .arg(run.spec, QString::fromUtf8(signalName(run.interruptedBy))));
        return interruptedExitCode(run.interruptedBy);
    }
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
