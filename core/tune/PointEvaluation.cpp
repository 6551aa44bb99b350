#include "tune/PointEvaluation.h"

#include <algorithm>

#include "run/ParallelRunner.h"

namespace sa {

std::string_view toString(PointStatus s) {
    switch (s) {
        case PointStatus::Ran:
            return "ran";
        case PointStatus::Refused:
            return "refused";
        case PointStatus::Diverged:
            return "diverged";
        case PointStatus::OverBudget:
            return "overBudget";
    }
    return "?";
}

bool PointEvaluation::measured() const {
    return status == PointStatus::Ran || status == PointStatus::OverBudget;
}

bool PointEvaluation::feasible(std::span<const Budget> budgets) const {
    return status == PointStatus::Ran && violation(budgets) == 0.0;
}

double PointEvaluation::violation(std::span<const Budget> budgets) const {
    double v = 0.0;
    for (std::size_t i = 0; i < budgets.size() && i < budgetValues.size(); ++i)
        v += std::max(0.0, budgetValues[i] / budgets[i].limit - 1.0);
    return v;
}

bool better(const PointEvaluation& a, const PointEvaluation& b, std::span<const Budget> budgets) {
    // An OverBudget point's violation is above 0: it ranks after every feasible point.
    const bool ranA = a.measured(), ranB = b.measured();
    if (ranA != ranB) return ranA;
    if (!ranA) return a.index < b.index;
    const double va = a.violation(budgets), vb = b.violation(budgets);
    if ((va == 0.0) != (vb == 0.0)) return va == 0.0;
    if (va == 0.0) {
        if (a.objective != b.objective) return a.objective < b.objective;
    } else if (va != vb) {
        return va < vb;
    }
    return a.index < b.index;
}

std::optional<PointEvaluation> evaluatePoint(std::span<const Scenario> training,
                                             const std::vector<TunedGain>& box,
                                             const std::vector<double>& gains,
                                             const TuneSettings& settings, const StopToken& stop) {
    PointEvaluation e;
    e.gains = gains;
    std::vector<Scenario> runs(training.begin(), training.end());
    for (Scenario& s : runs) applyGains(s, box, gains);
    try {
        // The gains are the same in every scenario: one check covers all. Their ranges
        // hold by the box; what can fail is a cross-field rule.
        validate(runs.front());
    } catch (const ValidationError& err) {
        e.status = PointStatus::Refused;
        e.note = err.what();
        return e;
    }
    const std::vector<RunResult> results =
        runAll(runs, settings.jobs, stop,
               settings.stopOverBudget ? limitsOf(settings.budgets) : RunLimits{});
    for (const RunResult& r : results)
        if (r.interruptedBy != 0) return std::nullopt;
    e.figures = summarize(results, settings.objective, settings.aggregate);
    if (e.figures.diverged > 0) {
        e.status = PointStatus::Diverged;
        e.note = e.figures.divergence;
        return e;
    }
    const auto stopped = std::find_if(results.begin(), results.end(),
                                      [](const RunResult& r) { return r.overLimit.has_value(); });
    if (stopped == results.end()) {
        e.objective = e.figures.objective;
        for (const Budget& b : settings.budgets)
            e.budgetValues.push_back(e.figures.worst(b.metric));
        return e;
    }
    // Each run's whole efforts are at least what it reached: exact for a run that ended,
    // a lower bound for one stopped at a limit.
    e.status = PointStatus::OverBudget;
    e.note = "training scenario " + std::to_string(stopped - results.begin() + 1) + " " +
             stopped->message;
    for (const Budget& b : settings.budgets) {
        double worst = 0.0;
        for (const RunResult& r : results)
            for (std::size_t j = 0; j < 2; ++j)
                worst =
                    std::max(worst, r.overLimit ? budgetValueOf(b.metric, r.overLimit->bounds[j])
                                                : budgetValueOf(b.metric, r.joints[j]));
        e.budgetValues.push_back(worst);
    }
    return e;
}

}  // namespace sa
