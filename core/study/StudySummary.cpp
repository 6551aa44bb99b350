#include "study/StudySummary.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "math/ParetoFront.h"

namespace sa {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using RowsByTask = std::map<std::size_t, std::vector<const ScenarioRecord*>>;

double mean(const std::vector<double>& v) {
    if (v.empty()) return kNaN;
    double sum = 0.0;
    for (const double x : v) sum += x;
    return sum / static_cast<double>(v.size());
}

double median(std::vector<double> v) {
    if (v.empty()) return kNaN;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

SetSummary summarizeSet(const std::vector<const ScenarioRecord*>& rows) {
    SetSummary s;
    std::vector<double> objective, steady, rms, settling, chattering;
    bool settledEverywhere = true;
    for (const ScenarioRecord* r : rows) {
        ++s.runs;
        s.held += r->budgetHeld ? 1 : 0;
        if (r->diverged) {
            ++s.diverged;
            continue;
        }
        objective.push_back(r->objective);
        steady.push_back(0.5 * (r->steadyRms[0] + r->steadyRms[1]));
        rms.push_back(0.5 * (r->rms[0] + r->rms[1]));
        const double later = std::max(r->settling[0], r->settling[1]);
        if (std::isnan(r->settling[0]) || std::isnan(r->settling[1])) settledEverywhere = false;
        settling.push_back(later);
        chattering.push_back(r->chattering);
        s.maxTorque = std::max(s.maxTorque, r->maxTorque);
    }
    s.meanObjective = mean(objective);
    s.medianObjective = median(objective);
    s.meanSteadyRms = mean(steady);
    s.meanRms = mean(rms);
    s.meanSettling = settledEverywhere ? mean(settling) : kNaN;
    s.meanChattering = mean(chattering);
    return s;
}

/// The law's observations for a ranking: its seeds' rows of one set, seed by seed.
std::vector<double> observations(const std::vector<const SearchRecord*>& seeds,
                                 const RowsByTask& rows, StudySet set) {
    std::vector<double> out;
    for (const SearchRecord* s : seeds) {
        const auto it = rows.find(s->task);
        if (it == rows.end()) continue;
        for (const ScenarioRecord* r : it->second)
            if (r->set == set)
                out.push_back(std::isnan(r->objective) ? StudySummary::kDivergedObjective
                                                       : r->objective);
    }
    return out;
}

std::vector<const ScenarioRecord*> rowsOf(const std::vector<const SearchRecord*>& searches,
                                          const RowsByTask& rows, StudySet set) {
    std::vector<const ScenarioRecord*> out;
    for (const SearchRecord* s : searches) {
        const auto it = rows.find(s->task);
        if (it == rows.end()) continue;
        for (const ScenarioRecord* r : it->second)
            if (r->set == set) out.push_back(r);
    }
    return out;
}

void place(StudySummary& out, const std::vector<std::vector<double>>& values, double level,
           bool stress) {
    Ranking& ranking = stress ? out.stressRanking : out.validationRanking;
    if (values.size() < 2 || values.front().empty()) {
        ranking.place.assign(values.size(), 1);
        ranking.level = level;
    } else {
        for (const std::vector<double>& v : values)
            if (v.size() != values.front().size())
                throw std::invalid_argument(
                    "study: the laws' scenario rows differ in number; the pairs need the "
                    "same observations");
        ranking = rankLaws(values, level);
    }
    for (std::size_t i = 0; i < out.laws.size(); ++i)
        (stress ? out.laws[i].stressPlace : out.laws[i].place) = ranking.place[i];
}

}  // namespace

StudySummary summarizeStudy(const StudyRecords& records, const std::vector<ControllerKind>& laws,
                            double level) {
    RowsByTask rows;
    for (const ScenarioRecord& r : records.scenarios) rows[r.task].push_back(&r);
    StudySummary out;
    std::vector<std::vector<double>> validation, stress;
    for (const ControllerKind k : laws) {
        std::vector<const SearchRecord*> seeds, front;
        for (const SearchRecord& s : records.searches)
            if (s.law == k) (s.kind == SearchKind::Seed ? seeds : front).push_back(&s);
        if (seeds.empty())
            throw std::invalid_argument("study: " + std::string(toString(k)) +
                                        " has no seed search in the rows");
        LawSummary l;
        l.law = k;
        l.searches = seeds.size();
        l.evaluationsMin = std::numeric_limits<std::size_t>::max();
        std::vector<double> objectives;
        const SearchRecord* best = nullptr;
        const auto better = [](const SearchRecord* a, const SearchRecord* b) {
            if (!b) return true;
            if (a->budgetMet != b->budgetMet) return a->budgetMet;
            if (std::isnan(b->objective)) return !std::isnan(a->objective);
            return a->objective < b->objective;
        };
        for (const SearchRecord* s : seeds) {
            l.searchesMet += s->budgetMet ? 1 : 0;
            l.converged += s->converged ? 1 : 0;
            l.evaluationsMin = std::min(l.evaluationsMin, s->evaluations);
            l.evaluationsMax = std::max(l.evaluationsMax, s->evaluations);
            l.evaluations += s->evaluations;
            l.overBudget += s->overBudget;
            l.cap = s->cap;
            if (!std::isnan(s->objective)) objectives.push_back(s->objective);
            if (better(s, best)) best = s;
        }
        l.bestTask = best->task;
        l.meanObjective = mean(objectives);
        double ss = 0.0;
        for (const double o : objectives) ss += (o - l.meanObjective) * (o - l.meanObjective);
        l.sdObjective = objectives.size() > 1
                            ? std::sqrt(ss / static_cast<double>(objectives.size() - 1))
                            : 0.0;
        l.bestObjective =
            objectives.empty() ? kNaN : *std::min_element(objectives.begin(), objectives.end());
        l.worstObjective =
            objectives.empty() ? kNaN : *std::max_element(objectives.begin(), objectives.end());
        l.validation = summarizeSet(rowsOf(seeds, rows, StudySet::Validation));
        l.stress = summarizeSet(rowsOf(seeds, rows, StudySet::Stress));
        validation.push_back(observations(seeds, rows, StudySet::Validation));
        stress.push_back(observations(seeds, rows, StudySet::Stress));
        out.laws.push_back(l);

        // The front: the first seed's search (the budget's own limit) and the others.
        std::vector<const SearchRecord*> points{seeds.front()};
        points.insert(points.end(), front.begin(), front.end());
        std::sort(points.begin(), points.end(), [](const SearchRecord* a, const SearchRecord* b) {
            return a->chatteringLimit < b->chatteringLimit;
        });
        for (const SearchRecord* s : points) {
            if (std::isnan(s->chatteringLimit)) continue;  // the budget limits no chattering
            const SetSummary v = summarizeSet(rowsOf({s}, rows, StudySet::Validation));
            FrontPoint p;
            p.law = k;
            p.limit = s->chatteringLimit;
            p.budgetMet = s->budgetMet;
            p.chattering = v.diverged > 0 || v.runs == 0 ? kNaN : v.meanChattering;
            p.tracking = v.diverged > 0 || v.runs == 0 ? kNaN : v.meanObjective;
            out.fronts.push_back(p);
        }
    }
    place(out, validation, level, false);
    place(out, stress, level, true);

    std::vector<ParetoPoint> all;
    for (const FrontPoint& p : out.fronts) all.push_back({p.chattering, p.tracking});
    for (const std::size_t i : paretoFront(all)) out.fronts[i].onCommonFront = true;
    for (const ControllerKind k : laws) {
        std::vector<std::size_t> mine;
        std::vector<ParetoPoint> pts;
        for (std::size_t i = 0; i < out.fronts.size(); ++i)
            if (out.fronts[i].law == k) {
                mine.push_back(i);
                pts.push_back(all[i]);
            }
        for (const std::size_t i : paretoFront(pts)) out.fronts[mine[i]].onFront = true;
    }
    return out;
}

}  // namespace sa
