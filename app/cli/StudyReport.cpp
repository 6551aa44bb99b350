// report.md of `slidingarm study`: the verdict, then the protocol, the tables and the
// figure (docs/study.md).
#include <cmath>
#include <cstdio>

#include "cli/StudyFiles.h"
#include "study/StudyVerdict.h"
#include "tune/SearchBox.h"

namespace sa::cli {

namespace {

std::string fig(double v, int digits = 4) {
    return studyFigure(v, digits);
}

std::string law(ControllerKind k) {
    return std::string(toString(k));
}

const SearchRecord* searchOf(const StudyRecords& r, std::size_t task) {
    for (const SearchRecord& s : r.searches)
        if (s.task == task) return &s;
    return nullptr;
}

std::string gainsText(ControllerKind k, const std::vector<double>& gains) {
    const std::vector<TunedGain> box = searchBox(k);
    std::string out;
    for (std::size_t i = 0; i < box.size() && i < gains.size(); ++i) {
        if (i > 0) out += ", ";
        const std::string_view symbol = box[i].field.info.symbol;
        out += symbol.empty() ? box[i].field.path : std::string(symbol);
        out += " = " + fig(gains[i], 3);
    }
    return out;
}

std::string setTable(const StudySummary& s, bool stress) {
    std::string out =
        "| law | place | median objective | mean objective | steady RMS (rad) | whole-run RMS "
        "(rad) | settling (s) | chattering (N·m/s) | max \\|τ\\| (N·m) | budget held | "
        "diverged |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const LawSummary& l : s.laws) {
        const SetSummary& v = stress ? l.stress : l.validation;
        out += "| " + law(l.law) + " | " + std::to_string(stress ? l.stressPlace : l.place) +
               " | " + fig(v.medianObjective) + " | " + fig(v.meanObjective) + " | " +
               fig(v.meanSteadyRms) + " | " + fig(v.meanRms) + " | " + fig(v.meanSettling, 3) +
               " | " + fig(v.meanChattering, 3) + " | " + fig(v.maxTorque, 3) + " | " +
               std::to_string(v.held) + " of " + std::to_string(v.runs) + " | " +
               std::to_string(v.diverged) + " |\n";
    }
    return out;
}

}  // namespace

QByteArray studyReport(const StudyInputs& in, const StudyRecords& records,
                       const StudySummary& summary) {
    const StudySettings& st = in.settings;
    std::string out = "# Study of " + in.spec.toStdString() + "\n\n## Verdict\n\n";
    for (const std::string& line : studyVerdict(summary, st)) out += "- " + line + "\n";

    out += "\n## Protocol\n\n";
    out += "- Laws: " + joinedNames(st.controllers) + "; each searched " +
           std::to_string(st.seeds) + " times (seeds " + std::to_string(st.firstSeed) + " to " +
           std::to_string(st.firstSeed + st.seeds - 1) +
           ") by the same optimiser (NLopt GN_ISRES, then LN_COBYLA).\n";
    out += "- Objective: `" + std::string(toString(st.objective)) +
           "`, the mean over both joints, aggregated by `" + std::string(toString(st.aggregate)) +
           "` over the training scenarios.\n";
    out += "- Budget `" + st.budgetText +
           "`, held on every joint of every training scenario; a run stops at the step a "
           "budget breaks, and the search is told by how much.\n";
    out += "- Envelope `" + st.envelope.text() + "`: training on its " +
           std::to_string(in.sets.training.size() - 1) + " corners and its centre (" +
           std::to_string(in.sets.training.size()) + " scenarios); validation on " +
           std::to_string(st.validationCount) + " scenarios drawn inside it and stress on " +
           std::to_string(st.stressCount) + " drawn outside it (draw seed " +
           std::to_string(st.drawSeed) + "; sets.csv lists them).\n";
    out += "- Cap: " + std::to_string(st.evaluationsPerGain) +
           " evaluations per tuned gain; a search ends earlier when its best has not improved "
           "by " +
           fig(st.convergenceTolerance, 2) + " (relative) over " +
           std::to_string(st.convergenceWindow) + " evaluations.\n";
    out +=
        "- Paired comparisons: every two laws over the same validation scenarios × seeds, "
        "Wilcoxon's signed-rank test (two-sided), p-values adjusted by Holm's method; laws "
        "share a place when no adjusted p is below " +
        fig(st.level, 2) + ". A diverged run counts as worse than any finished one.\n";
    if (!st.frontLimits.empty()) {
        out += "- Fronts: each law searched again (seed " + std::to_string(st.firstSeed) +
               ") with the chattering limit at";
        for (const double c : st.frontLimits) out += ' ' + fig(c, 3);
        out += " N·m/s, run on the validation set.\n";
    }

    out +=
        "\n## Searches (training envelope)\n\n"
        "| law | tuned gains (best seed) | cap | evaluations | converged | stopped over "
        "budget | seeds meeting the budget | objective mean | sd | best | worst |\n"
        "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const LawSummary& l : summary.laws) {
        const SearchRecord* best = searchOf(records, l.bestTask);
        out += "| " + law(l.law) + " | " + (best ? gainsText(l.law, best->gains) : "") + " | " +
               std::to_string(l.cap) + " | " + std::to_string(l.evaluationsMin) + "–" +
               std::to_string(l.evaluationsMax) + " | " + std::to_string(l.converged) + " of " +
               std::to_string(l.searches) + " | " + std::to_string(l.overBudget) + " of " +
               std::to_string(l.evaluations) + " | " + std::to_string(l.searchesMet) + " of " +
               std::to_string(l.searches) + " | " + fig(l.meanObjective) + " | " +
               fig(l.sdObjective, 2) + " | " + fig(l.bestObjective) + " | " +
               fig(l.worstObjective) + " |\n";
    }
    out += "\n## Validation (inside the envelope)\n\n" + setTable(summary, false);
    if (st.stressCount > 0)
        out += "\n## Stress (outside the envelope)\n\n" + setTable(summary, true);

    out +=
        "\n## Paired comparisons (validation)\n\n"
        "| law a | law b | median a − b | p | Holm p | lower |\n|---|---|---:|---:|---:|---|\n";
    for (const PairComparison& p : summary.validationRanking.pairs) {
        const std::string a = law(summary.laws[p.a].law), b = law(summary.laws[p.b].law);
        out += "| " + a + " | " + b + " | " + fig(p.medianDifference, 3) + " | " +
               fig(p.pValue, 2) + " | " + fig(p.adjustedP, 2) + " | " +
               (p.significant ? (p.aLower ? a : b) : std::string("not separated")) + " |\n";
    }
    if (!summary.fronts.empty()) {
        out +=
            "\n## Tracking against chattering\n\n![fronts](front.svg)\n\n"
            "| law | chattering limit | budget met | validation chattering (N·m/s) | "
            "objective | on its front | on the common front |\n"
            "|---|---:|---:|---:|---:|---:|---:|\n";
        for (const FrontPoint& p : summary.fronts)
            out += "| " + law(p.law) + " | " + fig(p.limit, 3) + " | " +
                   (p.budgetMet ? "yes" : "no") + " | " + fig(p.chattering, 3) + " | " +
                   fig(p.tracking) + " | " + (p.onFront ? "yes" : "") + " | " +
                   (p.onCommonFront ? "yes" : "") + " |\n";
    }
    out +=
        "\n## Files\n\n"
        "laws.csv (this report's figures per law), pairs.csv (every paired test, validation "
        "and stress), front.csv, front.svg and front.png, searches.csv (every search), "
        "scenarios.csv (every run of a searched law on a validation or stress scenario), "
        "sets.csv (the scenarios), tuned/NAME.json (each law at its best seed's gains), "
        "study.json (the plan).\n";
    return QByteArray::fromStdString(out);
}

}  // namespace sa::cli
