#include "PyStudy.h"

#include <cmath>
#include <stdexcept>

#include "control/ExternalLaws.h"
#include "study/StudyVerdict.h"

namespace sa::py {

namespace {

[[noreturn]] void refuse(const std::string& option, const std::string& why) {
    throw std::invalid_argument(std::string(option).append(": ").append(why));
}

}  // namespace

StudySettings studySettings(const Scenario& base, const StudyRequest& q) {
    StudySettings s = defaultStudySettings(base, q.quick);
    if (!q.controllers.empty()) {
        s.controllers.clear();
        for (const std::string& name : q.controllers) {
            ControllerKind k{};
            if (!parseController(name, k))
                refuse("controllers", std::string("unknown controller ")
                                          .append(name)
                                          .append("; one of ")
                                          .append(joinOptions(controllerNames())));
            if (isExternal(k))
                refuse("controllers", name +
                                          " is a law registered from Python; a study "
                                          "runs built-in laws only");
            s.controllers.push_back(k);
        }
    }
    if (q.seeds > 100) refuse("seeds", "must be a whole number in [1, 100]");
    if (q.seeds > 0) s.seeds = q.seeds;
    s.firstSeed = q.firstSeed;
    if (!q.objective.empty() && !parseObjective(q.objective, s.objective))
        refuse("objective", "must be steadyRms, rms, iae or itae, not " + q.objective);
    if (!q.aggregate.empty() && !parseAggregate(q.aggregate, s.aggregate))
        refuse("aggregate", "must be max or mean, not " + q.aggregate);
    std::string error;
    if (!q.budget.empty()) {
        const auto budgets = parseBudgets(q.budget, &error);
        if (!budgets) refuse("budget", error);
        s.budgets = *budgets;
        s.budgetText = q.budget;
        setDefaultFrontLimits(s);
    }
    if (!q.envelope.empty()) {
        const auto e = parseEnvelope(q.envelope, &error);
        if (!e) refuse("envelope", error);
        s.envelope = *e;
    }
    if (q.validate == 0 || q.validate > 1000) refuse("validate", "must be in [1, 1000]");
    if (q.validate > 0) s.validationCount = static_cast<std::size_t>(q.validate);
    if (q.stress > 1000) refuse("stress", "must be in [0, 1000]");
    if (q.stress >= 0) s.stressCount = static_cast<std::size_t>(q.stress);
    if (q.evaluationsPerGain > 10000) refuse("evals_per_gain", "must be in [1, 10000]");
    if (q.evaluationsPerGain > 0) s.evaluationsPerGain = q.evaluationsPerGain;
    if (q.noFronts) s.frontLimits.clear();
    if (!q.fronts.empty()) {
        for (const double c : q.fronts)
            if (!(std::isfinite(c) && c > 0.0))
                refuse("fronts", "must be chattering limits (N·m/s, positive)");
        if (std::isnan(s.budgetChattering()))
            refuse("fronts", "needs a chattering limit in the budget to replace");
        s.frontLimits = q.fronts;
    }
    if (q.level != 0.0) {
        if (!(q.level > 0.0 && q.level < 0.5)) refuse("level", "must be in (0, 0.5)");
        s.level = q.level;
    }
    s.drawSeed = q.drawSeed;
    s.jobs = q.jobs;
    return s;
}

StudyOutcome runStudy(const Scenario& base, const StudyRequest& q) {
    StudyOutcome out;
    out.settings = studySettings(base, q);
    std::string error;
    const std::optional<StudySets> sets = makeStudySets(base, out.settings, &error);
    if (!sets) throw std::invalid_argument(error);
    const std::size_t tasks = studyTasks(out.settings).size();
    out.records = runStudyTasks(*sets, out.settings, 0, tasks, {}, StopToken::none()).records;
    out.summary = summarizeStudy(out.records, out.settings.controllers, out.settings.level);
    out.verdict = studyVerdict(out.summary, out.settings);
    return out;
}

}  // namespace sa::py
