// fair-table.md and convergence.svg of `slidingarm tune` (cli/TuneFiles.h).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "cli/TuneFiles.h"
#include "params/Number.h"
#include "plot/Palette.h"
#include "run/Interrupt.h"

namespace sa::cli {

namespace {

std::string fixed(double v, int digits) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    return buf;
}

std::string general(double v) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "%.4g", v);
    return buf;
}

std::string figuresRow(const std::string& label, const SetFigures& f, const TuneSettings& s) {
    if (f.diverged > 0)
        return "| " + label + " | diverged in " + std::to_string(f.diverged) + " of " +
               std::to_string(f.runs) + " scenarios | | | | | | | |\n";
    return "| " + label + " | " + general(f.objective) + " | " + fixed(f.rms[0], 4) + " | " +
           fixed(f.rms[1], 4) + " | " +
           (f.maxErrorLate ? fixed(*f.maxErrorLate, 4) : std::string("n/a")) + " | " +
           fixed(f.chattering, 1) + " | " + fixed(f.maxTorque, 1) + " | " +
           fixed(f.torqueEnergy, 0) + " | " + (meetsBudgets(f, s) ? "yes" : "**no**") + " |\n";
}

std::string setList(const std::vector<SetPoint>& set) {
    std::string out;
    for (const SetPoint& p : set) out += (out.empty() ? "" : "; ") + p.label();
    return out;
}

// "1 s at 1000 Hz", or "0.5 to 2 s at 1000 Hz" when the set's runs differ.
std::string lengthOf(const std::vector<SetPoint>& set, const Scenario& base) {
    const auto range = [&](auto get, const char* unit) {
        double lo = INFINITY, hi = -INFINITY;
        for (const SetPoint& p : set) {
            const double v = get(p.applied(base));
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
        return (lo == hi ? number(lo) : number(lo) + " to " + number(hi)) + unit;
    };
    return range([](const Scenario& s) { return s.loop.duration; }, " s") + " at " +
           range([](const Scenario& s) { return s.loop.rate; }, " Hz");
}

constexpr const char* kHeader =
    "| controller, gains | objective | RMS e₁ | RMS e₂ | max \\|e\\| late | chattering (N·m/s) "
    "| max \\|τ\\| (N·m) | ∫τ² (N²m²s) | budget met |\n"
    "|---|---:|---:|---:|---:|---:|---:|---:|---|\n";

}  // namespace

QByteArray fairTableMarkdown(const std::vector<TunedLaw>& laws, const TuneRun& run) {
    const TuneSettings& st = run.settings;
    std::string out = "# A fair Table I: every controller tuned the same way\n\n";
    const std::string base = lengthOf({SetPoint{}}, run.base),
                      training = lengthOf(run.training, run.base),
                      validation = lengthOf(run.validation, run.base);
    out += "`slidingarm tune " + run.spec.toStdString() + "`: plant " +
           std::string(toString(run.base.plant.kind)) + ", " +
           (training == base && validation == base
                ? base
                : "training " + training + ", validation " + validation) +
           ". Objective **" + std::string(toString(st.objective)) +
           "** (per scenario the mean of both joints), the " + std::string(toString(st.aggregate)) +
           " over the training scenarios, under the budget **" + run.budgetText +
           "** on every joint of every training scenario. Every law: NLopt GN_ISRES then "
           "LN_COBYLA, at most " +
           std::to_string(st.evaluations) + " evaluations, seed " + std::to_string(st.seed) +
           (st.convergenceWindow > 0
                ? std::string("; each phase ends once the best objective improved by no more than ")
                      .append(general(st.convergenceTolerance))
                      .append(" (relative) over ")
                      .append(std::to_string(st.convergenceWindow))
                      .append(" evaluations")
                : std::string()) +
           (st.stopOverBudget ? "; a run stops at the step its efforts break the budget"
                              : "; every run to its end") +
           ".\n\n";
    if (run.interruptedBy != 0) {
        out += "**Interrupted** by " + std::string(signalName(run.interruptedBy)) +
               ", a partial result: the search stopped early; each law shows the best point it "
               "had evaluated, and the validation of a law cut short was not run.";
        std::string rest;
        for (std::size_t i = laws.size(); i < run.controllers.size(); ++i)
            rest += (rest.empty() ? "" : ", ") + std::string(toString(run.controllers[i]));
        if (!rest.empty()) out += " Not started: " + rest + ".";
        out += "\n\n";
    }
    out += "Training (" + std::to_string(run.training.size()) + " scenarios, `" + run.trainText +
           "`): " + setList(run.training) + ".\n\n";
    out += "Validation (" + std::to_string(run.validation.size()) + " scenarios, `" +
           run.validateText + "`): " + setList(run.validation) + ".\n\n";
    out +=
        "RMS per joint: the mean over the set; max |e| late (after loop.settleWindow), "
        "chattering, max |τ| and ∫τ²: the worst joint of the worst scenario.\n\n";
    for (const bool training : {true, false}) {
        out += training ? "## Training\n\n" : "## Validation (scenarios the tuner never saw)\n\n";
        out += kHeader;
        for (const TunedLaw& l : laws) {
            const std::string name(toString(l.result.controller));
            const std::optional<SetFigures>& hand = training ? l.handTraining : l.handValidation;
            out += hand ? figuresRow(name + ", hand-tuned", *hand, st)
                        : "| " + name + ", hand-tuned | not run (interrupted) | | | | | | | |\n";
            if (!l.result.best) {
                out += "| " + name + ", tuned | no point ran to its end | | | | | | | |\n";
            } else if (training) {
                out += figuresRow("**" + name + ", tuned**", l.result.best->figures, st);
            } else if (l.tunedValidation) {
                out += figuresRow("**" + name + ", tuned**", *l.tunedValidation, st);
            } else {
                out += "| " + name + ", tuned | not validated (interrupted) | | | | | | | |\n";
            }
        }
        out += "\n";
    }
    out +=
        "## Tuned gains\n\n| controller | evaluations | best at | budget met | gains |\n"
        "|---|---:|---:|---|---|\n";
    for (const TunedLaw& l : laws) {
        const TuneResult& r = l.result;
        out += "| " + std::string(toString(r.controller)) + " | " +
               std::to_string(r.evaluations.size()) + (r.converged ? " (converged)" : "") + " | " +
               (r.best ? std::to_string(r.best->index) : std::string("–")) + " | " +
               (r.budgetMet(st.budgets) ? "yes" : "**no**") + " | " +
               (r.best ? gainsText(l, l.tuned, false) : std::string("–")) + " |\n";
    }
    out += "\nHand-tuned gains: the scenario's own (";
    for (std::size_t i = 0; i < laws.size(); ++i)
        out += (i ? "; " : "") + std::string(toString(laws[i].result.controller)) + ": " +
               gainsText(laws[i], run.base, false);
    out += ").\n";
    return QByteArray::fromStdString(out);
}

QByteArray convergenceSvg(const std::vector<TunedLaw>& laws, const TuneRun& run) {
    constexpr double W = 760, H = 460, left = 70, right = 170, top = 40, bottom = 50;
    using namespace ui::colour;
    constexpr std::array<QRgb, 8> colours{kBlue,   kRed,   kGreen, kPurple,
                                          kOrange, kBrown, kPink,  kCyan};
    std::vector<std::vector<double>> series;
    double lo = INFINITY, hi = -INFINITY;
    std::size_t n = 1;
    for (const TunedLaw& l : laws) {
        series.push_back(bestSoFar(l.result, run.settings));
        n = std::max(n, series.back().size());
        for (double v : series.back())
            if (std::isfinite(v) && v > 0) lo = std::min(lo, v), hi = std::max(hi, v);
    }
    if (!(lo <= hi)) lo = 1e-3, hi = 1.0;
    double d0 = std::floor(std::log10(lo)), d1 = std::ceil(std::log10(hi));
    if (d1 <= d0) d1 = d0 + 1;
    const auto x = [&](double i) { return left + (W - left - right) * i / double(n); };
    const auto y = [&](double v) {
        return top + (H - top - bottom) * (d1 - std::log10(v)) / (d1 - d0);
    };
    std::string out =
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"760\" height=\"460\" "
        "viewBox=\"0 0 760 460\" font-family=\"sans-serif\" font-size=\"12\">\n"
        "<rect width=\"760\" height=\"460\" fill=\"white\"/>\n";
    out += "<text x=\"" + fixed(left, 0) + "\" y=\"24\" font-size=\"14\">Best " +
           std::string(toString(run.settings.objective)) +
           " meeting the budget, against evaluations</text>\n";
    for (double d = d0; d <= d1; ++d)
        for (int m : {1, 2, 5}) {
            const double v = m * std::pow(10.0, d);
            if (d == d1 && m > 1) break;
            const std::string yy = fixed(y(v), 1);
            out += "<line x1=\"" + fixed(left, 0) + "\" x2=\"" + fixed(W - right, 0) + "\" y1=\"" +
                   yy + "\" y2=\"" + yy + "\" stroke=\"" + (m == 1 ? "#bbb" : "#eee") + "\"/>\n";
            out += "<text x=\"" + fixed(left - 6, 0) + "\" y=\"" + fixed(y(v) + 4, 1) +
                   "\" text-anchor=\"end\">" + general(v) + "</text>\n";
        }
    // Round ticks: a step of 1, 2 or 5 × 10^k giving at most six of them.
    double tick = std::pow(10.0, std::floor(std::log10(double(n) / 5.0)));
    for (const double m : {1.0, 2.0, 5.0, 10.0})
        if (double(n) / (tick * m) <= 6.0) {
            tick *= m;
            break;
        }
    for (double i = 0; i <= double(n) + 1e-9; i += tick) {
        out += "<text x=\"" + fixed(x(i), 1) + "\" y=\"" + fixed(H - bottom + 18, 0) +
               "\" text-anchor=\"middle\">" + fixed(i, 0) + "</text>\n";
    }
    out += "<text x=\"" + fixed((left + W - right) / 2, 0) + "\" y=\"" + fixed(H - 12, 0) +
           "\" text-anchor=\"middle\">evaluation</text>\n";
    out += "<rect x=\"" + fixed(left, 0) + "\" y=\"" + fixed(top, 0) + "\" width=\"" +
           fixed(W - left - right, 0) + "\" height=\"" + fixed(H - top - bottom, 0) +
           "\" fill=\"none\" stroke=\"#333\"/>\n";
    for (std::size_t s = 0; s < series.size(); ++s) {
        // A step line: the best so far holds until the next improvement.
        std::string pts;
        double held = NAN;
        const auto point = [&](double i, double v) {
            pts += fixed(x(i), 1) + ',' + fixed(y(v), 1) + ' ';
        };
        for (std::size_t i = 0; i < series[s].size(); ++i) {
            const double v = series[s][i];
            if (!std::isfinite(v) || v == held) continue;
            if (std::isfinite(held)) point(double(i), held);
            point(double(i), v);
            held = v;
        }
        if (std::isfinite(held)) point(double(series[s].size()), held);
        const std::string c = hex(colours[s % colours.size()]).toStdString();
        if (!pts.empty())
            out += "<polyline fill=\"none\" stroke=\"" + c + "\" stroke-width=\"1.8\" points=\"" +
                   pts + "\"/>\n";
        const std::string ly = fixed(top + 16 + 20.0 * double(s), 0);
        out += "<line x1=\"" + fixed(W - right + 12, 0) + "\" x2=\"" + fixed(W - right + 36, 0) +
               "\" y1=\"" + ly + "\" y2=\"" + ly + "\" stroke=\"" + c +
               "\" stroke-width=\"2\"/>\n<text x=\"" + fixed(W - right + 42, 0) + "\" y=\"" +
               fixed(top + 20 + 20.0 * double(s), 0) + "\">" +
               std::string(toString(laws[s].result.controller)) + "</text>\n";
    }
    out += "</svg>\n";
    return QByteArray::fromStdString(out);
}

}  // namespace sa::cli
