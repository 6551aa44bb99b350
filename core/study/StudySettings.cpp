#include "study/StudySettings.h"

#include <cmath>
#include <limits>

#include "tune/SearchBox.h"

namespace sa {

std::size_t StudySettings::evaluationCap(ControllerKind k) const {
    return evaluationsPerGain * controllerEntry(k).tunableGains().size();
}

double StudySettings::budgetChattering() const {
    for (const Budget& b : budgets)
        if (b.metric == BudgetMetric::Chattering) return b.limit;
    return std::numeric_limits<double>::quiet_NaN();
}

TuneSettings StudySettings::tuneSettings(ControllerKind k, std::uint64_t seed,
                                         double chattering) const {
    TuneSettings t;
    t.objective = objective;
    t.aggregate = aggregate;
    t.budgets = budgets;
    if (!std::isnan(chattering))
        for (Budget& b : t.budgets)
            if (b.metric == BudgetMetric::Chattering) b.limit = chattering;
    t.evaluations = evaluationCap(k);
    t.seed = seed;
    t.jobs = jobs;
    t.convergenceWindow = convergenceWindow;
    t.convergenceTolerance = convergenceTolerance;
    t.stopOverBudget = true;
    return t;
}

void setDefaultFrontLimits(StudySettings& s) {
    s.frontLimits.clear();
    const double c = s.budgetChattering();
    if (std::isnan(c)) return;
    const std::vector<double> full{0.25, 0.5, 1.0, 2.0, 4.0}, quick{0.5, 1.0, 2.0};
    for (const double f : s.quick ? quick : full) s.frontLimits.push_back(f * c);
}

StudySettings defaultStudySettings(const Scenario& base, bool quick) {
    StudySettings s;
    s.controllers.assign(allControllers().begin(), allControllers().end());
    s.budgetText = std::string(kDefaultStudyBudget);
    s.budgets = *parseBudgets(kDefaultStudyBudget, nullptr);
    s.envelope = defaultEnvelope(base);
    s.quick = quick;
    if (quick) {
        s.seeds = 2;
        s.evaluationsPerGain = 25;
        s.convergenceWindow = 30;
        s.validationCount = 8;
        s.stressCount = 4;
    }
    setDefaultFrontLimits(s);
    return s;
}

}  // namespace sa
