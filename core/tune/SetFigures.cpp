#include "tune/SetFigures.h"

#include <algorithm>

namespace sa {

double SetFigures::worst(BudgetMetric b) const {
    switch (b) {
        case BudgetMetric::Chattering:
            return chattering;
        case BudgetMetric::MaxTorque:
            return maxTorque;
        case BudgetMetric::TorqueEnergy:
            return torqueEnergy;
    }
    return maxTorque;
}

double scenarioObjective(TuneObjective o, const RunResult& r) {
    return 0.5 * (objectiveOf(o, r.joints[0]) + objectiveOf(o, r.joints[1]));
}

SetFigures summarize(std::span<const RunResult> runs, TuneObjective objective,
                     TuneAggregate aggregate) {
    SetFigures f;
    f.runs = runs.size();
    bool lateEverywhere = true;
    double late = 0.0, sum = 0.0, worst = 0.0;
    for (const RunResult& r : runs) {
        if (r.status == RunStatus::Diverged && f.diverged++ == 0) f.divergence = r.message;
        const double o = scenarioObjective(objective, r);
        sum += o;
        worst = std::max(worst, o);
        for (std::size_t j = 0; j < 2; ++j) {
            const JointMetrics& m = r.joints[j];
            f.rms[j] += m.rmsError / static_cast<double>(runs.size());
            if (m.maxErrorAfter)
                late = std::max(late, *m.maxErrorAfter);
            else
                lateEverywhere = false;
            f.chattering = std::max(f.chattering, m.chattering);
            f.maxTorque = std::max(f.maxTorque, m.maxTorque);
            f.torqueEnergy = std::max(f.torqueEnergy, m.torqueEnergy);
        }
    }
    if (lateEverywhere && !runs.empty()) f.maxErrorLate = late;
    f.objective = aggregate == TuneAggregate::Max || runs.empty()
                      ? worst
                      : sum / static_cast<double>(runs.size());
    return f;
}

}  // namespace sa
