#include "study/StudyVerdict.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

namespace sa {

namespace {

std::string fig(double v, int digits = 3) {
    return studyFigure(v, digits);
}

std::string percent(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.0f %%", 100.0 * v);
    return buf;
}

std::string name(ControllerKind k) {
    return std::string(toString(k));
}

const PairComparison* pairOf(const Ranking& r, std::size_t i, std::size_t j) {
    for (const PairComparison& p : r.pairs)
        if ((p.a == i && p.b == j) || (p.a == j && p.b == i)) return &p;
    return nullptr;
}

/// True when law i's values are the lower ones in the pair.
bool lower(const PairComparison& p, std::size_t i) {
    return p.a == i ? p.aLower : !p.aLower;
}

std::string objectiveWords(TuneObjective o) {
    switch (o) {
        case TuneObjective::SteadyRms:
            return "steady RMS error (after loop.settleWindow)";
        case TuneObjective::Rms:
            return "RMS error over the whole run";
        case TuneObjective::Iae:
            return "IAE";
        case TuneObjective::Itae:
            return "ITAE";
    }
    return "objective";
}

/// The laws' indices by place, then by median objective: the order every list uses.
std::vector<std::size_t> byPlace(const StudySummary& s, bool stress) {
    std::vector<std::size_t> order(s.laws.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    const auto placeOf = [&](std::size_t i) {
        return stress ? s.laws[i].stressPlace : s.laws[i].place;
    };
    const auto objectiveOf = [&](std::size_t i) {
        return stress ? s.laws[i].stress.medianObjective : s.laws[i].validation.medianObjective;
    };
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        if (placeOf(a) != placeOf(b)) return placeOf(a) < placeOf(b);
        return objectiveOf(a) < objectiveOf(b);
    });
    return order;
}

/// "1. fsmc; 2. sta, smc; 4. ...": the places of one ranking.
std::string places(const StudySummary& s, bool stress) {
    std::string out;
    std::size_t last = 0;
    for (const std::size_t i : byPlace(s, stress)) {
        const std::size_t place = stress ? s.laws[i].stressPlace : s.laws[i].place;
        if (place != last) {
            if (!out.empty()) out += "; ";
            out += std::to_string(place) + ". ";
            last = place;
        } else {
            out += ", ";
        }
        out += name(s.laws[i].law);
    }
    return out;
}

std::vector<ControllerKind> atPlace(const StudySummary& s, std::size_t place, bool stress) {
    std::vector<ControllerKind> out;
    for (const std::size_t i : byPlace(s, stress))
        if ((stress ? s.laws[i].stressPlace : s.laws[i].place) == place)
            out.push_back(s.laws[i].law);
    return out;
}

std::string paperClaim(const StudySummary& s) {
    const auto index = [&](ControllerKind k) -> std::optional<std::size_t> {
        for (std::size_t i = 0; i < s.laws.size(); ++i)
            if (s.laws[i].law == k) return i;
        return std::nullopt;
    };
    const auto p = index(ControllerKind::NftsmcT2);
    const auto t = index(ControllerKind::Tsmc), f = index(ControllerKind::Fsmc);
    if (!p || (!t && !f)) return {};
    const Ranking& r = s.validationRanking;
    std::string out = "**The paper's ranking** (nftsmc-t2 ahead of tsmc and fsmc): ";
    bool first = true;
    for (const auto& other : {t, f}) {
        if (!other) continue;
        const PairComparison* c = pairOf(r, *p, *other);
        if (!c) continue;
        out += first ? "" : "; ";
        first = false;
        out += "against " + name(s.laws[*other].law) + ", nftsmc-t2 is ";
        if (!c->significant)
            out += "not separated from it (Holm-adjusted p = " + fig(c->adjustedP, 2) + ")";
        else if (lower(*c, *p))
            out += "better (adjusted p = " + fig(c->adjustedP, 2) + "): the claim holds";
        else
            out += "worse (adjusted p = " + fig(c->adjustedP, 2) + "): the claim is reversed";
    }
    if (t && f) {
        if (const PairComparison* c = pairOf(r, *t, *f)) {
            out += "; tsmc against fsmc: ";
            out += !c->significant ? "not separated"
                   : lower(*c, *t) ? "tsmc better, as the paper has it"
                                   : "fsmc better, against the paper";
        }
    }
    return out + ".";
}

}  // namespace

std::string studyFigure(double v, int digits) {
    if (std::isnan(v)) return "–";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    return buf;
}

std::string joinedNames(const std::vector<ControllerKind>& laws) {
    std::string out;
    for (std::size_t i = 0; i < laws.size(); ++i) {
        if (i > 0) out += i + 1 == laws.size() ? " and " : ", ";
        out += name(laws[i]);
    }
    return out;
}

std::vector<std::string> studyVerdict(const StudySummary& s, const StudySettings& st) {
    std::vector<std::string> out;
    const std::vector<ControllerKind> best = atPlace(s, 1, false);
    const std::size_t runs = s.laws.empty() ? 0 : s.laws.front().validation.runs;
    std::string first = "**Best on validation** (" + std::to_string(runs) +
                        " runs per law: " + std::to_string(st.validationCount) +
                        " scenarios drawn inside the envelope × " + std::to_string(st.seeds) +
                        " seeds; " + objectiveWords(st.objective) + "): " + joinedNames(best);
    if (best.size() > 1)
        first += ", which no paired test separates at the " + percent(st.level) +
                 " level (Wilcoxon signed-rank, Holm-corrected)";
    else if (s.laws.size() > 1)
        first += ", ahead of every other law at the " + percent(st.level) +
                 " level (Wilcoxon signed-rank, Holm-corrected)";
    for (const LawSummary& l : s.laws)
        if (l.place == 1 && l.validation.held < l.validation.runs)
            first += "; but " + name(l.law) + " broke the budget on " +
                     std::to_string(l.validation.runs - l.validation.held) + " of its " +
                     std::to_string(l.validation.runs) + " validation runs";
    out.push_back(first + ". Places: " + places(s, false) +
                  " (laws that share a place are not separated).");
    if (std::string claim = paperClaim(s); !claim.empty()) out.push_back(claim);

    std::vector<ControllerKind> held, broke;
    std::string broken;
    for (const LawSummary& l : s.laws) {
        if (l.validation.held == l.validation.runs) {
            held.push_back(l.law);
        } else {
            broke.push_back(l.law);
            broken += (broken.empty() ? "" : ", ") + name(l.law) + " " +
                      std::to_string(l.validation.held) + " of " +
                      std::to_string(l.validation.runs);
        }
    }
    std::string budget = "**The budget** (" + st.budgetText + ", enforced on every training " +
                         "scenario) held on every validation run for ";
    budget += held.empty() ? std::string("no law") : joinedNames(held);
    if (!broke.empty()) budget += "; it held on fewer for " + broken;
    out.push_back(budget + ".");

    double spread = 0.0;
    ControllerKind widest{};
    for (const LawSummary& l : s.laws)
        if (l.meanObjective > 0.0 &&
            l.worstObjective - l.bestObjective > spread * l.meanObjective) {
            spread = (l.worstObjective - l.bestObjective) / l.meanObjective;
            widest = l.law;
        }
    std::vector<double> medians;
    for (const LawSummary& l : s.laws) medians.push_back(l.validation.medianObjective);
    std::sort(medians.begin(), medians.end());
    std::string seeds = "**Seeds**: the tuned training objective moved by at most " +
                        percent(spread) + " of its mean between seeds (" + name(widest) + ")";
    if (medians.size() > 1 && medians[0] > 0.0) {
        const double ratio = medians[1] / medians[0];
        seeds += "; the two lowest validation medians differ by " +
                 (ratio < 2.0    ? percent(ratio - 1.0)
                  : ratio < 10.0 ? "a factor of " + fig(ratio, 2)
                                 : "a factor of " + std::to_string(std::lround(ratio)));
    }
    out.push_back(seeds + ".");

    if (!s.laws.empty() && s.laws.front().stress.runs > 0) {
        const std::vector<ControllerKind> first = atPlace(s, 1, true);
        std::string stress = "**Outside the envelope** (" + std::to_string(st.stressCount) +
                             " stress scenarios × " + std::to_string(st.seeds) + " seeds): ";
        stress += first.size() == s.laws.size()
                      ? "no law is separated from the others"
                      : "best " + joinedNames(first) + ". Places: " + places(s, true);
        out.push_back(stress + ".");
    }

    std::vector<const FrontPoint*> common;
    for (const FrontPoint& p : s.fronts)
        if (p.onCommonFront) common.push_back(&p);
    if (!common.empty()) {
        std::stable_sort(
            common.begin(), common.end(),
            [](const FrontPoint* a, const FrontPoint* b) { return a->chattering < b->chattering; });
        std::string front =
            "**Tracking against chattering**: on the common front (no point of "
            "any law better in both), in rising chattering, ";
        for (std::size_t i = 0; i < common.size();) {
            std::size_t j = i;
            while (j + 1 < common.size() && common[j + 1]->law == common[i]->law) ++j;
            front += i == 0 ? "" : ", then ";
            front +=
                name(common[i]->law) + (i == j ? " at " : " from ") + fig(common[i]->chattering) +
                (i == j ? "" : " to " + fig(common[j]->chattering)) + " N·m/s (objective " +
                fig(common[i]->tracking) + (i == j ? "" : " to " + fig(common[j]->tracking)) + ")";
            i = j + 1;
        }
        front += ": which law is best depends on the chattering allowed.";
        out.push_back(front);
    }
    return out;
}

}  // namespace sa
