#include "cli/StudyOptions.h"

#include <cmath>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cli/CommandLine.h"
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
              kDrawSeed = QStringLiteral("draw-seed"), kJobs = QStringLiteral("jobs");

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

}  // namespace

bool readStudySettings(const QCommandLineParser& p, StudySettings& s) {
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
        return refuseOption(kObjective, p.value(kObjective),
                            QStringLiteral("must be steadyRms, rms, iae or itae"));
    if (p.isSet(kAggregate) && !parseAggregate(p.value(kAggregate).toStdString(), s.aggregate))
        return refuseOption(kAggregate, p.value(kAggregate), QStringLiteral("must be max or mean"));
    if (p.isSet(kBudget)) {
        std::string error;
        const auto budgets = parseBudgets(p.value(kBudget).toStdString(), &error);
        if (!budgets) return refuseOption(kBudget, p.value(kBudget), QString::fromStdString(error));
        s.budgets = *budgets;
        s.budgetText = p.value(kBudget).toStdString();
        setDefaultFrontLimits(s);
    }
    if (p.isSet(kEnvelope)) {
        std::string error;
        const auto e = parseEnvelope(p.value(kEnvelope).toStdString(), &error);
        if (!e) return refuseOption(kEnvelope, p.value(kEnvelope), QString::fromStdString(error));
        s.envelope = *e;
    }
    if (p.isSet(kConverge)) {
        const std::string text = p.value(kConverge).toStdString();
        const std::vector<std::string_view> parts = commaParts(text);
        const std::optional<double> w = positiveNumber(parts[0]);
        const std::optional<double> tol =
            parts.size() == 2 ? positiveNumber(parts[1]) : std::optional<double>(1e-3);
        if (parts.size() > 2 || !w || *w != std::floor(*w) || *w > 100000 || !tol || *tol >= 1.0)
            return refuseOption(kConverge, p.value(kConverge),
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
                    return refuseOption(
                        kFronts, p.value(kFronts),
                        QStringLiteral("must be chattering limits (N·m/s, positive) "
                                       "separated by commas, or none"));
                s.frontLimits.push_back(*v);
            }
        if (!s.frontLimits.empty() && std::isnan(s.budgetChattering()))
            return refuseOption(kFronts, p.value(kFronts),
                                QStringLiteral("needs a chattering limit in --budget to replace"));
    }
    if (p.isSet(kLevel)) {
        const std::optional<double> v = positiveNumber(p.value(kLevel).toStdString());
        if (!v || *v >= 0.5)
            return refuseOption(kLevel, p.value(kLevel), QStringLiteral("must be in (0, 0.5)"));
        s.level = *v;
    }
    return true;
}

bool readStudyShard(const QCommandLineParser& p, std::size_t tasks, RunRange& range) {
    range = {0, tasks};
    if (!p.isSet(kStudyShard)) return true;
    const QString text = p.value(kStudyShard);
    const QStringList kn = text.split('/');
    bool okK = false, okN = false;
    const qulonglong k = kn.size() == 2 ? kn[0].toULongLong(&okK) : 0;
    const qulonglong n = kn.size() == 2 ? kn[1].toULongLong(&okN) : 0;
    if (!okK || !okN || k < 1 || k > n || n > tasks)
        return refuseOption(
            kStudyShard, text,
            QStringLiteral("must be K/N with 1 <= K <= N <= %1 (the study's tasks)").arg(tasks));
    range = shardRange(tasks, k, n);
    return true;
}

void addStudyOptions(QCommandLineParser& p) {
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
    p.addOption(
        {kStudyQuick, QStringLiteral("A small study for a first look (see the defaults).")});
    p.addOption({kJobs, QStringLiteral("Threads (default 0: one per core)."), QStringLiteral("J")});
    p.addOption({kStudyShard,
                 QStringLiteral("Runs the K-th of N contiguous parts of the searches and writes "
                                "its rows only."),
                 QStringLiteral("K/N")});
    p.addOption({kStudyMerge,
                 QStringLiteral("Joins shard folders (the arguments after SCENARIO), given "
                                "with the same options as the shards, into the whole study.")});
}

}  // namespace sa::cli
