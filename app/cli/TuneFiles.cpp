#include "cli/TuneFiles.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "io/CsvCell.h"
#include "params/Number.h"

namespace sa::cli {

namespace {

std::string num(double v) {
    return number(v);
}

// The union of every law's searched gains, in the order first met.
std::vector<std::string> gainColumns(const std::vector<TunedLaw>& laws) {
    std::vector<std::string> cols;
    for (const TunedLaw& l : laws)
        for (const TunedGain& g : l.result.box)
            if (std::find(cols.begin(), cols.end(), g.field.path) == cols.end())
                cols.push_back(g.field.path);
    return cols;
}

void figuresCells(std::string& out, const SetFigures& f) {
    out += ',' + std::to_string(f.runs) + ',' + std::to_string(f.diverged) + ',';
    if (f.diverged == 0) {
        out += num(f.objective) + ',' + num(f.rms[0]) + ',' + num(f.rms[1]) + ',';
        out += (f.maxErrorLate ? num(*f.maxErrorLate) : "") + ',';
        out += num(f.chattering) + ',' + num(f.maxTorque) + ',' + num(f.torqueEnergy);
    } else {
        out += ",,,,,,";
    }
}

}  // namespace

std::string gainsText(const TunedLaw& l, const Scenario& s, bool exact) {
    std::string out;
    for (const TunedGain& g : l.result.box) {
        if (!out.empty()) out += ", ";
        out += g.field.path.substr(g.field.path.find('.') + 1);
        out += " = ";
        char shortForm[32];
        std::snprintf(shortForm, sizeof shortForm, "%.4g", g.field.get(s));
        out += exact ? number(g.field.get(s)) : std::string(shortForm);
    }
    return out;
}

bool meetsBudgets(const SetFigures& f, const TuneSettings& settings) {
    if (f.diverged > 0) return false;
    for (const Budget& b : settings.budgets)
        if (f.worst(b.metric) > b.limit) return false;
    return true;
}

std::vector<double> bestSoFar(const TuneResult& r, const TuneSettings& settings) {
    std::vector<double> out;
    double best = NAN;
    for (const PointEvaluation& e : r.evaluations) {
        if (e.feasible(settings.budgets) && !(e.objective >= best)) best = e.objective;
        out.push_back(best);
    }
    return out;
}

QByteArray tuningCsv(const std::vector<TunedLaw>& laws, const TuneRun& run) {
    const std::vector<std::string> cols = gainColumns(laws);
    std::string out = "controller,evaluation,search,status,objective";
    for (const Budget& b : run.settings.budgets) out += ',' + std::string(toString(b.metric));
    out += ",feasible,bestSoFar";
    for (const std::string& c : cols) out += ',' + c;
    out += ",note\n";
    for (const TunedLaw& l : laws) {
        const std::vector<double> best = bestSoFar(l.result, run.settings);
        for (const PointEvaluation& e : l.result.evaluations) {
            out += std::string(toString(l.result.controller)) + ',' + std::to_string(e.index) +
                   ',' + (e.local ? "local" : "global") + ',' + std::string(toString(e.status)) +
                   ',';
            if (e.status == PointStatus::Ran) out += num(e.objective);
            // An over-budget point's values are lower bounds, the broken one above its limit.
            for (std::size_t i = 0; i < run.settings.budgets.size(); ++i)
                out += ',' + (e.measured() ? num(e.budgetValues[i]) : std::string());
            out += std::string(",") + (e.feasible(run.settings.budgets) ? "1" : "0") + ',';
            if (!std::isnan(best[e.index])) out += num(best[e.index]);
            for (const std::string& c : cols) {
                out += ',';
                for (std::size_t i = 0; i < l.result.box.size(); ++i)
                    if (l.result.box[i].field.path == c) out += num(e.gains[i]);
            }
            out += ',';
            io::appendCsvCell(out, e.note);
            out += '\n';
        }
    }
    return QByteArray::fromStdString(out);
}

QByteArray convergenceCsv(const std::vector<TunedLaw>& laws, const TuneRun& run) {
    std::string out = "controller,evaluation,bestFeasibleObjective\n";
    for (const TunedLaw& l : laws) {
        const std::vector<double> best = bestSoFar(l.result, run.settings);
        for (std::size_t i = 0; i < best.size(); ++i)
            out += std::string(toString(l.result.controller)) + ',' + std::to_string(i) + ',' +
                   (std::isnan(best[i]) ? std::string() : num(best[i])) + '\n';
    }
    return QByteArray::fromStdString(out);
}

QByteArray fairTableCsv(const std::vector<TunedLaw>& laws, const TuneRun& run) {
    std::string out =
        "controller,gains,set,scenarios,diverged,objective,rmsError1,rmsError2,maxErrorAfter,"
        "chattering,maxTorque,torqueEnergy,budgetMet,evaluations,values\n";
    for (const TunedLaw& l : laws) {
        const auto row = [&](const char* gains, const char* set, const SetFigures* f,
                             const Scenario& s, bool met) {
            out += std::string(toString(l.result.controller)) + ',' + gains + ',' + set;
            if (f)
                figuresCells(out, *f);
            else
                out += ",,,,,,,,,";
            out += std::string(",") + (met ? "1" : "0") + ',' +
                   std::to_string(l.result.evaluations.size()) + ',';
            io::appendCsvCell(out, gainsText(l, s));
            out += '\n';
        };
        const auto meets = [&](const SetFigures& f) { return meetsBudgets(f, run.settings); };
        for (const auto& [set, f] :
             {std::pair{"training", &l.handTraining}, std::pair{"validation", &l.handValidation}})
            row("hand", set, *f ? &**f : nullptr, run.base, *f && meets(**f));
        if (!l.result.best) continue;
        row("tuned", "training", &l.result.best->figures, l.tuned,
            l.result.budgetMet(run.settings.budgets));
        row("tuned", "validation", l.tunedValidation ? &*l.tunedValidation : nullptr, l.tuned,
            l.tunedValidation && meets(*l.tunedValidation));
    }
    return QByteArray::fromStdString(out);
}

}  // namespace sa::cli
