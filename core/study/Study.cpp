#include "study/Study.h"

#include <cmath>
#include <limits>
#include <mutex>

#include "params/Number.h"
#include "run/ParallelRunner.h"
#include "sim/Disturbance.h"
#include "tune/SearchBox.h"
#include "tune/SetFigures.h"
#include "tune/Tuner.h"

namespace sa {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The drawn scenarios' noise streams: their own seeds, so no two share a realisation.
void seedNoise(const Scenario& base, std::vector<SetPoint>& points, int firstSeed) {
    const bool sensor = base.sensor.noise > 0.0;
    const bool disturbance = base.disturbance.kind == DisturbanceKind::Noise;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const double seed = static_cast<double>(firstSeed) + static_cast<double>(i);
        if (sensor) points[i].changes.emplace_back(*findScenarioField("sensor.seed"), seed);
        if (disturbance)
            points[i].changes.emplace_back(*findScenarioField("disturbance.seed"), seed);
    }
}

bool makeSet(const Scenario& base, const std::vector<SetPoint>& points, std::string_view name,
             std::vector<Scenario>& out, std::string* error) {
    for (const SetPoint& p : points) {
        out.push_back(p.applied(base));
        try {
            validate(out.back());
        } catch (const ValidationError& e) {
            *error =
                std::string(name).append(" scenario ").append(p.label()).append(" is refused: ");
            error->append(e.what());
            return false;
        }
    }
    return true;
}

ScenarioRecord figuresOf(const RunResult& r, const StudySettings& s,
                         const std::vector<Budget>& budgets) {
    ScenarioRecord row;
    row.diverged = r.status == RunStatus::Diverged;
    row.objective = row.diverged ? kNaN : scenarioObjective(s.objective, r);
    row.budgetHeld = !row.diverged;
    for (std::size_t j = 0; j < 2; ++j) {
        const JointMetrics& m = r.joints[j];
        row.steadyRms[j] = m.steadyRms.value_or(kNaN);
        row.rms[j] = m.rmsError;
        row.settling[j] = m.settlingTime.value_or(kNaN);
        row.chattering = std::max(row.chattering, m.chattering);
        row.maxTorque = std::max(row.maxTorque, m.maxTorque);
        for (const Budget& b : budgets)
            if (!(budgetValueOf(b.metric, m) <= b.limit)) row.budgetHeld = false;
    }
    return row;
}

/// One task's rows, or nullopt when `stop` cut it short.
std::optional<StudyRecords> runTask(std::size_t index, const StudyTask& task, const StudySets& sets,
                                    const StudySettings& s, const StopToken& stop) {
    TuneSettings ts = s.tuneSettings(task.law, task.seed, task.chatteringLimit);
    ts.jobs = 1;  // the tasks are the parallel work
    const TuneResult r = tune(task.law, sets.training, ts, {}, stop);
    if (r.interruptedBy != 0 || r.stopped) return std::nullopt;
    StudyRecords out;
    SearchRecord search;
    search.task = index;
    search.kind = task.kind;
    search.law = task.law;
    search.seed = task.seed;
    search.chatteringLimit =
        std::isnan(task.chatteringLimit) ? s.budgetChattering() : task.chatteringLimit;
    search.cap = ts.evaluations;
    search.evaluations = r.evaluations.size();
    search.converged = r.converged;
    for (const PointEvaluation& e : r.evaluations) {
        search.overBudget += e.status == PointStatus::OverBudget ? 1 : 0;
        search.refused += e.status == PointStatus::Refused ? 1 : 0;
        search.diverged += e.status == PointStatus::Diverged ? 1 : 0;
    }
    const bool ran = r.best && r.best->status == PointStatus::Ran;
    search.objective = ran ? r.best->objective : kNaN;
    search.budgetMet = r.budgetMet(ts.budgets);
    if (r.best) search.gains = r.best->gains;
    out.searches.push_back(search);
    if (!r.best) return out;
    const auto runSet = [&](const std::vector<Scenario>& set, StudySet which) {
        std::vector<Scenario> runs = set;
        for (Scenario& sc : runs) {
            sc.control.controller.kind = task.law;
            applyGains(sc, r.box, r.best->gains);
        }
        const std::vector<RunResult> results = runAll(runs, 1, stop);
        for (std::size_t i = 0; i < results.size(); ++i) {
            if (results[i].interruptedBy != 0) return false;
            ScenarioRecord row = figuresOf(results[i], s, ts.budgets);
            row.task = index;
            row.set = which;
            row.scenario = i;
            out.scenarios.push_back(row);
        }
        return true;
    };
    if (!runSet(sets.validation, StudySet::Validation)) return std::nullopt;
    if (task.kind == SearchKind::Seed && !runSet(sets.stress, StudySet::Stress))
        return std::nullopt;
    return out;
}

}  // namespace

std::optional<StudySets> makeStudySets(const Scenario& base, const StudySettings& s,
                                       std::string* error) {
    StudySets sets;
    for (const EnvelopeFactor& f : s.envelope.factors)
        for (const FieldSegment& seg : f.fields)
            for (const ControllerKind k : s.controllers)
                for (const TunedGain& g : searchBox(k))
                    if (g.field.path == seg.field.path) {
                        *error = seg.field.path + " is a gain the study searches for " +
                                 std::string(toString(k)) + "; the envelope cannot change it";
                        return std::nullopt;
                    }
    sets.trainingPoints = envelopeCorners(s.envelope);
    sets.validationPoints = drawInside(s.envelope, s.validationCount, s.drawSeed);
    sets.stressPoints = drawOutside(s.envelope, s.stressCount, s.drawSeed);
    seedNoise(base, sets.validationPoints, 1000);
    seedNoise(base, sets.stressPoints, 2000);
    if (!makeSet(base, sets.trainingPoints, "training", sets.training, error) ||
        !makeSet(base, sets.validationPoints, "validation", sets.validation, error) ||
        !makeSet(base, sets.stressPoints, "stress", sets.stress, error))
        return std::nullopt;
    if (s.objective == TuneObjective::SteadyRms)
        for (const std::vector<Scenario>* set : {&sets.training, &sets.validation, &sets.stress})
            for (const Scenario& sc : *set) {
                const double end = static_cast<double>(sc.loop.stepCount()) / sc.loop.rate;
                if (end <= sc.loop.settleWindow) {
                    *error =
                        "the objective steadyRms needs every run to last past "
                        "loop.settleWindow = " +
                        number(sc.loop.settleWindow) + " s; the runs end at " + number(end) + " s";
                    return std::nullopt;
                }
            }
    return sets;
}

std::vector<StudyTask> studyTasks(const StudySettings& s) {
    std::vector<StudyTask> tasks;
    for (const ControllerKind k : s.controllers)
        for (std::size_t i = 0; i < s.seeds; ++i)
            tasks.push_back({SearchKind::Seed, k, s.firstSeed + i, kNaN});
    const double own = s.budgetChattering();
    for (const ControllerKind k : s.controllers)
        for (const double limit : s.frontLimits)
            if (limit != own) tasks.push_back({SearchKind::Front, k, s.firstSeed, limit});
    return tasks;
}

StudyPart runStudyTasks(const StudySets& sets, const StudySettings& s, std::size_t first,
                        std::size_t end, const StudyProgress& progress, const StopToken& stop) {
    const std::vector<StudyTask> tasks = studyTasks(s);
    end = std::min(end, tasks.size());
    first = std::min(first, end);
    std::vector<std::optional<StudyRecords>> done(end - first);
    std::mutex lock;
    std::size_t finished = 0;
    forEachParallel(end - first, s.jobs, [&](std::size_t i) {
        if (stop.requested()) return;
        done[i] = runTask(first + i, tasks[first + i], sets, s, stop);
        if (!done[i]) return;
        const std::lock_guard<std::mutex> guard(lock);
        ++finished;
        if (progress) progress(finished, done[i]->searches.front());
    });
    StudyPart part;
    for (std::optional<StudyRecords>& d : done) {
        if (!d) {
            part.complete = false;
            continue;
        }
        part.records.searches.insert(part.records.searches.end(), d->searches.begin(),
                                     d->searches.end());
        part.records.scenarios.insert(part.records.scenarios.end(), d->scenarios.begin(),
                                      d->scenarios.end());
    }
    return part;
}

}  // namespace sa
