// `slidingarm study SCENARIO`: every law tuned over an envelope of scenarios at several
// seeds under one budget, validated inside and outside it, compared pair by pair, and
// searched again for its front of tracking against chattering; a report with the
// verdict (docs/study.md).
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
#include "cli/ProgressLine.h"
#include "cli/StudyFiles.h"
#include "cli/StudyOptions.h"
#include "io/ScenarioIo.h"
#include "run/ExitCodes.h"
#include "run/ParallelRunner.h"
#include "run/Sweep.h"
#include "study/StudyVerdict.h"
#include "tune/SearchBox.h"

namespace sa::cli {

namespace {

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
    addStudyOptions(p);
    p.addOption({QStringLiteral("quiet"), QStringLiteral("No progress line on the terminal.")});
    addScenarioOptions(p, false);
    if (const auto code = parseOrExit(p, args, "study")) return *code;
    const QStringList positional = p.positionalArguments();
    const bool merging = p.isSet(kStudyMerge);
    if (positional.isEmpty() || (!merging && positional.size() != 1) ||
        (merging && positional.size() < 2)) {
        printError(merging ? QStringLiteral("study --merge: expects SCENARIO and the shard "
                                            "folders (see slidingarm study --help)")
                           : QStringLiteral("study: expects one SCENARIO (see slidingarm "
                                            "study --help)"));
        return kExitBadInput;
    }
    if (merging && p.isSet(kStudyShard)) {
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
    in.settings = defaultStudySettings(in.base, p.isSet(kStudyQuick));
    if (!readStudySettings(p, in.settings)) return kExitBadInput;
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
    if (!readStudyShard(p, in.tasks, range)) return kExitBadInput;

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
    if (p.isSet(kStudyShard)) return writeShard(out, in, part.records, range);
    return writeWhole(out, in, part.records, progress.seconds());
}

}  // namespace sa::cli
