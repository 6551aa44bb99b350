// `slidingarm study SCENARIO`: every law tuned over an envelope of scenarios at several
// seeds under one budget, validated inside and outside it, compared pair by pair, and
// searched again for its front of tracking against chattering; a report with the
// verdict (docs/study.md).
#include <QCommandLineParser>
#include <QDir>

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
#include "cli/StudyFiles.h"
#include "io/ScenarioIo.h"
#include "params/Number.h"
#include "run/ExitCodes.h"
#include "run/ParallelRunner.h"
#include "run/Sweep.h"
#include "study/StudyVerdict.h"
#include "tune/SearchBox.h"

namespace sa::cli {

namespace {

const QString kSeeds = QStringLiteral("seeds"), kFirstSeed = QStringLiteral("first-seed"),
              kBudget = QStringLiteral("budget"), kObjective = QStringLiteral("objective"),
              kAggregate = QStringLiteral("aggregate"), kEnvelope = QStringLiteral("envelope"),
              kValidate = QStringLiteral("validate"), kStress = QStringLiteral("stress"),
              kPerGain = QStringLiteral("evals-per-gain"), kConverge = QStringLiteral("converge"),
              kFronts = QStringLiteral("fronts"), kLevel = QStringLiteral("level"),
              kDrawSeed = QStringLiteral("draw-seed"), kQuick = QStringLiteral("quick"),
              kJobs = QStringLiteral("jobs"), kShard = QStringLiteral("shard"),
              kMerge = QStringLiteral("merge");

bool refuse(const QString& name, const QString& value, const QString& why) {
    printError(QStringLiteral("command line: ") + optionError("--" + name, value, why));
    return false;
}

std::vector<std::string_view> commaParts(std::string_view s) {
    std::vector<std::string_view> parts;
    while (true) {
        const std::size_t at = s.find(',');
        parts.push_back(s.substr(0, at));
        if (at == std::string_view::npos) return parts;
        s.remove_prefix(at + 1);
    }
}

std::optional<double> positiveNumber(std::string_view text) {
    std::string t(text);
    while (!t.empty() && t.front() == ' ') t.erase(t.begin());
    while (!t.empty() && t.back() == ' ') t.pop_back();
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    if (t.empty() || end != t.c_str() + t.size() || !std::isfinite(v) || v <= 0.0)
        return std::nullopt;
    return v;
}

// The options into s (its defaults already there); false after printing the refusal.
bool readSettings(const QCommandLineParser& p, const Scenario& base, StudySettings& s) {
    if (!readControllers(p, s.controllers)) return false;
    qulonglong seeds = s.seeds, first = s.firstSeed, validate = s.validationCount,
               stress = s.stressCount, perGain = s.evaluationsPerGain, draw = s.drawSeed;
    if (!readWholeNumber(p, kSeeds, 1, 100, seeds) ||
        !readWholeNumber(p, kFirstSeed, 0, 1000000000, first) ||
        !readWholeNumber(p, kValidate, 1, 1000, validate) ||
        !readWholeNumber(p, kStress, 0, 1000, stress) ||
        !readWholeNumber(p, kPerGain, 1, 10000, perGain) ||
        !readWholeNumber(p, kDrawSeed, 0, 1000000000, draw) || !readJobs(p, s.jobs))
        return false;
    s.seeds = seeds;
    s.firstSeed = first;
    s.validationCount = validate;
    s.stressCount = stress;
    s.evaluationsPerGain = perGain;
    s.drawSeed = draw;
    if (p.isSet(kObjective) && !parseObjective(p.value(kObjective).toStdString(), s.objective))
        return refuse(kObjective, p.value(kObjective),
                      QStringLiteral("must be steadyRms, rms, iae or itae"));
    if (p.isSet(kAggregate) && !parseAggregate(p.value(kAggregate).toStdString(), s.aggregate))
        return refuse(kAggregate, p.value(kAggregate), QStringLiteral("must be max or mean"));
    if (p.isSet(kBudget)) {
        std::string error;
        const auto budgets = parseBudgets(p.value(kBudget).toStdString(), &error);
        if (!budgets) return refuse(kBudget, p.value(kBudget), QString::fromStdString(error));
        s.budgets = *budgets;
        s.budgetText = p.value(kBudget).toStdString();
        setDefaultFrontLimits(s);
    }
    if (p.isSet(kEnvelope)) {
        std::string error;
        const auto e = parseEnvelope(p.value(kEnvelope).toStdString(), &error);
        if (!e) return refuse(kEnvelope, p.value(kEnvelope), QString::fromStdString(error));
        s.envelope = *e;
    }
    (void)base;
    if (p.isSet(kConverge)) {
        const std::string text = p.value(kConverge).toStdString();
        const std::vector<std::string_view> parts = commaParts(text);
        const std::optional<double> w = positiveNumber(parts[0]);
        const std::optional<double> tol =
            parts.size() == 2 ? positiveNumber(parts[1]) : std::optional<double>(1e-3);
        if (parts.size() > 2 || !w || *w != std::floor(*w) || *w > 100000 || !tol || *tol >= 1.0)
            return refuse(kConverge, p.value(kConverge),
                          QStringLiteral("must read W[,TOL]: a window of 1 to 100000 "
                                         "evaluations and a relative tolerance in (0, 1)"));
        s.convergenceWindow = static_cast<std::size_t>(*w);
        s.convergenceTolerance = *tol;
    }
    if (p.isSet(kFronts)) {
        s.frontLimits.clear();
        const std::string text = p.value(kFronts).toStdString();
        if (text != "none")
            for (const std::string_view part : commaParts(text)) {
                const std::optional<double> v = positiveNumber(part);
                if (!v)
                    return refuse(kFronts, p.value(kFronts),
                                  QStringLiteral("must be chattering limits (N·m/s, positive) "
                                                 "separated by commas, or none"));
                s.frontLimits.push_back(*v);
            }
        if (!s.frontLimits.empty() && std::isnan(s.budgetChattering()))
            return refuse(kFronts, p.value(kFronts),
                          QStringLiteral("needs a chattering limit in --budget to replace"));
    }
    if (p.isSet(kLevel)) {
        const std::optional<double> v = positiveNumber(p.value(kLevel).toStdString());
        if (!v || *v >= 0.5)
            return refuse(kLevel, p.value(kLevel), QStringLiteral("must be in (0, 0.5)"));
        s.level = *v;
    }
    return true;
}

// --shard K/N as a task range; false after printing the refusal.
bool readShard(const QCommandLineParser& p, std::size_t tasks, RunRange& range) {
    range = {0, tasks};
    if (!p.isSet(kShard)) return true;
    const QString text = p.value(kShard);
    const QStringList kn = text.split('/');
    bool okK = false, okN = false;
    const qulonglong k = kn.size() == 2 ? kn[0].toULongLong(&okK) : 0;
    const qulonglong n = kn.size() == 2 ? kn[1].toULongLong(&okN) : 0;
    if (!okK || !okN || k < 1 || k > n || n > tasks)
        return refuse(
            kShard, text,
            QStringLiteral("must be K/N with 1 <= K <= N <= %1 (the study's tasks)").arg(tasks));
    range = shardRange(tasks, k, n);
    return true;
}

int writeWhole(CommandOutputs& out, const StudyInputs& in, const StudyRecords& records,
               double seconds) {
    const StudySummary summary =
        summarizeStudy(records, in.settings.controllers, in.settings.level);
    QString error;
    if (!out.makeDirectory(&error)) return out.failed(error);
    const QDir dir(out.dir());
    QStringList names;
    const auto stage = [&](const QString& name, const QByteArray& bytes) {
        names << name;
        return out.files().stage(dir.filePath(name), bytes, &error);
    };
    for (const LawSummary& l : summary.laws) {
        const SearchRecord* best = nullptr;
        for (const SearchRecord& s : records.searches)
            if (s.task == l.bestTask) best = &s;
        if (!best || best->gains.empty()) continue;
        Scenario tuned = in.base;
        tuned.control.controller.kind = l.law;
        applyGains(tuned, searchBox(l.law), best->gains);
        const QString law = QString::fromUtf8(toString(l.law).data());
        if (!stage(QStringLiteral("tuned/") + law + QStringLiteral(".json"),
                   io::scenarioToJson(tuned, QStringLiteral("%1 tuned by slidingarm study %2, "
                                                            "seed %3")
                                                 .arg(law, in.spec)
                                                 .arg(best->seed))))
            return out.failed(error);
    }
    const QByteArray svg = frontSvg(summary, in);
    const std::optional<QByteArray> png = frontPng(svg, &error);
    if (!png) return out.failed(error);
    if (!stage(QStringLiteral("searches.csv"),
               QByteArray::fromStdString(searchesCsv(records.searches))) ||
        !stage(QStringLiteral("scenarios.csv"),
               QByteArray::fromStdString(scenariosCsv(records.scenarios))) ||
        !stage(QStringLiteral("laws.csv"), lawsCsv(summary)) ||
        !stage(QStringLiteral("pairs.csv"), pairsCsv(summary, in.settings)) ||
        !stage(QStringLiteral("front.csv"), frontCsv(summary)) ||
        !stage(QStringLiteral("sets.csv"), setsCsv(in.sets)) ||
        !stage(QStringLiteral("front.svg"), svg) || !stage(QStringLiteral("front.png"), *png) ||
        !stage(QStringLiteral("report.md"), studyReport(in, records, summary)))
        return out.failed(error);
    names << QStringLiteral("study.json");
    if (!out.files().stage(dir.filePath(names.back()), studyRecord(in, 0, in.tasks, names),
                           &error) ||
        !out.files().commit(&error))
        return out.failed(error);
    std::printf("study of %s: %zu searches in %.1f s; wrote %s (report.md, laws.csv, front.svg)\n",
                qPrintable(in.spec), records.searches.size(), seconds, qPrintable(out.dir()));
    for (const std::string& line : studyVerdict(summary, in.settings))
        std::printf("  %s\n", line.c_str());
    bool unmet = false;
    for (const LawSummary& l : summary.laws)
        if (l.searchesMet == 0) {
            unmet = true;
            printError(QStringLiteral("%1: %2 met the budget %3 in none of its %4 searches")
                           .arg(in.spec, QString::fromUtf8(toString(l.law).data()),
                                QString::fromStdString(in.settings.budgetText))
                           .arg(l.searches));
        }
    return unmet ? kExitBudgetUnmet : kExitOk;
}

int writeShard(CommandOutputs& out, const StudyInputs& in, const StudyRecords& records,
               const RunRange& range) {
    QString error;
    if (!out.makeDirectory(&error)) return out.failed(error);
    const QDir dir(out.dir());
    const QStringList names{QStringLiteral("searches.csv"), QStringLiteral("scenarios.csv"),
                            QStringLiteral("study.json")};
    if (!out.files().stage(dir.filePath(names[0]),
                           QByteArray::fromStdString(searchesCsv(records.searches)), &error) ||
        !out.files().stage(dir.filePath(names[1]),
                           QByteArray::fromStdString(scenariosCsv(records.scenarios)), &error) ||
        !out.files().stage(dir.filePath(names[2]), studyRecord(in, range.begin, range.end, names),
                           &error) ||
        !out.files().commit(&error))
        return out.failed(error);
    std::printf(
        "study of %s: tasks %zu to %zu of %zu; wrote %s (merge the shards with "
        "--merge)\n",
        qPrintable(in.spec), range.begin, range.end, in.tasks, qPrintable(out.dir()));
    return kExitOk;
}

int merge(CommandOutputs& out, const StudyInputs& in, const QStringList& dirs) {
    std::vector<ShardRows> shards;
    for (const QString& d : dirs) {
        QString error;
        std::optional<ShardRows> s = readShard(d, in, &error);
        if (!s) {
            printError(error);
            return kExitBadInput;
        }
        shards.push_back(std::move(*s));
    }
    std::sort(shards.begin(), shards.end(),
              [](const ShardRows& a, const ShardRows& b) { return a.first < b.first; });
    std::size_t next = 0;
    StudyRecords all;
    for (std::size_t i = 0; i < shards.size(); ++i) {
        if (shards[i].first != next) {
            printError(QStringLiteral("study --merge: %1 task(s) %2 to %3")
                           .arg(shards[i].first < next ? QStringLiteral("two shards hold")
                                                       : QStringLiteral("no shard holds"))
                           .arg(std::min(next, shards[i].first))
                           .arg(std::max(next, shards[i].first)));
            return kExitBadInput;
        }
        next = shards[i].end;
        all.searches.insert(all.searches.end(), shards[i].records.searches.begin(),
                            shards[i].records.searches.end());
        all.scenarios.insert(all.scenarios.end(), shards[i].records.scenarios.begin(),
                             shards[i].records.scenarios.end());
    }
    if (next != in.tasks) {
        printError(
            QStringLiteral("study --merge: no shard holds tasks %1 to %2").arg(next).arg(in.tasks));
        return kExitBadInput;
    }
    return writeWhole(out, in, all, 0.0);
}

}  // namespace

int studyCommand(const QStringList& args) {
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Runs the study's protocol (docs/study.md): every listed law tuned at several seeds "
        "under one budget held on every scenario of the training envelope (its corners and "
        "centre), each tuned law run on scenarios drawn inside the envelope (validation) and "
        "outside it (stress), every two laws compared pair by pair (Wilcoxon signed-rank, "
        "Holm), and each law searched again under other chattering limits for its front. "
        "Writes DIR/report.md (the verdict first), laws.csv, pairs.csv, front.csv, "
        "front.svg and .png, searches.csv, scenarios.csv, sets.csv, tuned/NAME.json and "
        "study.json.\n"
        "Exit codes: 0 done, 1 output not written, 2 bad input, 4 some law met the budget in "
        "none of its searches, 130/143 interrupted (nothing written)."));
    addScenarioAndOut(p, QStringLiteral("e.g. :paper-table1"));
    addControllersOption(p);
    p.addOption(
        {kSeeds, QStringLiteral("Searches per law (default 5; --quick 2)."), QStringLiteral("N")});
    p.addOption(
        {kFirstSeed, QStringLiteral("Seed of the first search (default 1)."), QStringLiteral("S")});
    p.addOption({kBudget,
                 QStringLiteral("Limits on every joint of every training scenario (default "
                                "'%1').")
                     .arg(QString::fromUtf8(kDefaultStudyBudget.data())),
                 QStringLiteral("B")});
    p.addOption({kObjective,
                 QStringLiteral("steadyRms (default: the RMS error after loop.settleWindow), "
                                "rms, iae or itae."),
                 QStringLiteral("O")});
    p.addOption({kAggregate, QStringLiteral("max (default: the worst training scenario) or mean."),
                 QStringLiteral("A")});
    p.addOption({kEnvelope,
                 QStringLiteral("The envelope, FIELD=LO..HI[&FIELD=LO..HI][;...] (default: "
                                "uncertainty, initial error of both signs, disturbance and "
                                "the arm's imperfections around SCENARIO; see docs/study.md)."),
                 QStringLiteral("E")});
    p.addOption({kValidate,
                 QStringLiteral("Scenarios drawn inside the envelope (default 16; --quick 8)."),
                 QStringLiteral("N")});
    p.addOption({kStress,
                 QStringLiteral("Scenarios drawn outside the envelope (default 8; --quick 4)."),
                 QStringLiteral("N")});
    p.addOption(
        {kDrawSeed, QStringLiteral("Seed of those draws (default 1)."), QStringLiteral("S")});
    p.addOption({kPerGain,
                 QStringLiteral("The search's cap per tuned gain (default 60; --quick 25)."),
                 QStringLiteral("N")});
    p.addOption({kConverge,
                 QStringLiteral("A search ends when its best has not improved by TOL "
                                "(relative) over W evaluations (default 60,0.001; --quick "
                                "30,0.001)."),
                 QStringLiteral("W[,TOL]")});
    p.addOption({kFronts,
                 QStringLiteral("Chattering limits of the fronts, N·m/s (default the "
                                "budget's times 0.25, 0.5, 1, 2, 4; --quick 0.5, 1, 2), or none."),
                 QStringLiteral("LIST")});
    p.addOption({kLevel, QStringLiteral("Significance level of the paired tests (default 0.05)."),
                 QStringLiteral("L")});
    p.addOption({kQuick, QStringLiteral("A small study for a first look (see the defaults).")});
    p.addOption({kJobs, QStringLiteral("Threads (default 0: one per core)."), QStringLiteral("J")});
    p.addOption({kShard,
                 QStringLiteral("Runs the K-th of N contiguous parts of the searches and writes "
                                "its rows only."),
                 QStringLiteral("K/N")});
    p.addOption(
        {kMerge, QStringLiteral("Joins shard folders (the arguments after SCENARIO), given "
                                "with the same options as the shards, into the whole study.")});
    p.addOption({QStringLiteral("quiet"), QStringLiteral("No progress line on the terminal.")});
    addScenarioOptions(p, false);
    if (const auto code = parseOrExit(p, args, "study")) return *code;
    const QStringList positional = p.positionalArguments();
    const bool merging = p.isSet(kMerge);
    if (positional.isEmpty() || (!merging && positional.size() != 1) ||
        (merging && positional.size() < 2)) {
        printError(merging ? QStringLiteral("study --merge: expects SCENARIO and the shard "
                                            "folders (see slidingarm study --help)")
                           : QStringLiteral("study: expects one SCENARIO (see slidingarm "
                                            "study --help)"));
        return kExitBadInput;
    }
    if (merging && p.isSet(kShard)) {
        printError(QStringLiteral("command line: --merge and --shard exclude each other"));
        return kExitBadInput;
    }
    StudyInputs in;
    in.spec = positional.front();
    try {
        in.base = loadWithOverrides(in.spec, p).scenario;
    } catch (const io::ScenarioError& e) {
        printError(QString::fromStdString(e.what()));
        return kExitBadInput;
    }
    in.settings = defaultStudySettings(in.base, p.isSet(kQuick));
    if (!readSettings(p, in.base, in.settings)) return kExitBadInput;
    {
        std::string error;
        std::optional<StudySets> sets = makeStudySets(in.base, in.settings, &error);
        if (!sets) {
            printError(in.spec + QStringLiteral(": ") + QString::fromStdString(error));
            return kExitBadInput;
        }
        in.sets = std::move(*sets);
    }
    in.plan = studyPlan(in.base, in.settings);
    in.tasks = studyTasks(in.settings).size();
    RunRange range;
    if (!readShard(p, in.tasks, range)) return kExitBadInput;

    CommandOutputs out(in.spec, outputDirectory(p, in.spec), false);
    if (merging) return merge(out, in, positional.mid(1));

    out.watchInterrupts();
    const StudySettings& st = in.settings;
    std::printf(
        "slidingarm study %s: %zu laws x %zu seeds, %zu training, %zu validation and "
        "%zu stress scenarios, %zu front limits; tasks %zu to %zu of %zu on %zu "
        "threads\n",
        qPrintable(in.spec), st.controllers.size(), st.seeds, in.sets.training.size(),
        in.sets.validation.size(), in.sets.stress.size(), st.frontLimits.size(), range.begin,
        range.end, in.tasks, threadCount(st.jobs, range.end - range.begin));
    std::fflush(stdout);
    ProgressLine progress(p);
    const StudyPart part = runStudyTasks(
        in.sets, st, range.begin, range.end,
        [&](std::size_t finished, const SearchRecord& last) {
            progress.update(
                finished == range.end - range.begin,
                "study %4zu/%zu searches; last %s seed %llu: %s %.4g in %zu "
                "evaluations",
                finished, range.end - range.begin, std::string(toString(last.law)).c_str(),
                static_cast<unsigned long long>(last.seed),
                std::string(toString(st.objective)).c_str(), last.objective, last.evaluations);
        },
        out.stop());
    progress.end();
    out.workDone();
    if (!part.complete || out.partial())
        return out.nothingWritten(out.interruption() + QStringLiteral(" after %1 of %2 searches")
                                                           .arg(part.records.searches.size())
                                                           .arg(range.end - range.begin),
                                  QString());
    if (p.isSet(kShard)) return writeShard(out, in, part.records, range);
    return writeWhole(out, in, part.records, progress.seconds());
}

}  // namespace sa::cli
