#include "PySweep.h"

#include <cmath>
#include <stdexcept>

#include "control/ExternalLaws.h"
#include "io/SweepCsv.h"
#include "params/Number.h"
#include "run/Sweep.h"

namespace sa::py {

namespace {

[[noreturn]] void refuse(const std::string& what) {
    throw std::invalid_argument(what);
}

// The numeric field at path, as `--vary` and `--spread` accept it.
ScenarioField fieldAt(const std::string& path) {
    FieldLookup kind{};
    std::optional<ScenarioField> f = findScenarioField(path, &kind);
    if (f && !f->flag) return *f;
    if (kind == FieldLookup::Choice || (f && f->flag))
        refuse(std::string(path).append(" is not a number (a choice or a switch)"));
    refuse(std::string("unknown field ")
               .append(path)
               .append("; a numeric field such as uncertainty.percent or disturbance.amplitude"));
}

SweepPlan planOf(const Scenario& base, const SweepRequest& q) {
    SweepPlan plan;
    plan.base = base;
    if ((q.draws > 0) == !q.grid.empty())
        refuse("give either a grid (vary) or Monte Carlo draws with spreads");
    std::vector<std::string> named;
    auto once = [&](const std::string& path) {
        for (const std::string& n : named)
            if (n == path) refuse(path + " is varied twice");
        named.push_back(path);
    };
    for (const auto& [path, from, to, n] : q.grid) {
        const SweepAxis axis{fieldAt(path), from, to, n};
        once(axis.field.path);
        if (!std::isfinite(from) || !std::isfinite(to)) refuse(path + ": FROM and TO are numbers");
        if (const auto why = axis.refusal()) refuse(path + ": " + *why);
        plan.grid.push_back(axis);
    }
    plan.draws = q.draws;
    plan.seed = q.seed;
    for (const auto& [path, x] : q.spreads) {
        const ScenarioField f = fieldAt(path);
        once(f.path);
        if (!(x >= 0) || !std::isfinite(x)) refuse(path + ": the spread is a number >= 0");
        if (f.info.integer) refuse(path + " is a whole number; vary it on a grid");
        const double at = f.get(base);
        for (const double v : {at - x, at + x})
            if (!f.info.range.contains(v))
                refuse(std::string(path)
                           .append(" ± ")
                           .append(number(x))
                           .append(" reaches ")
                           .append(number(v))
                           .append(", outside the field's range ")
                           .append(f.info.range.describe()));
        plan.spreads.push_back({f, x});
    }
    if (q.draws > 0 && plan.spreads.empty()) refuse("Monte Carlo draws need at least one spread");
    if (q.draws == 0 && !q.spreads.empty()) refuse("spreads go with Monte Carlo draws, not a grid");
    double points = 1;
    for (const SweepAxis& a : plan.grid) points *= static_cast<double>(a.count);
    if (points > 1e6) refuse("the grid has more than 10^6 points");
    for (const std::string& name : q.controllers) {
        ControllerKind k{};
        if (!parseController(name, k))
            refuse(std::string("unknown controller ")
                       .append(name)
                       .append("; one of ")
                       .append(joinOptions(controllerNames())));
        plan.controllers.push_back(k);
    }
    if (plan.controllers.empty()) refuse("no controller to sweep");
    return plan;
}

}  // namespace

std::string sweepCsvText(const Scenario& base, const SweepRequest& q) {
    const SweepPlan plan = planOf(base, q);
    std::size_t jobs = q.jobs;
    for (const ControllerKind k : plan.controllers)
        if (isExternal(k)) jobs = 1;  // the calling thread alone: it has Python's thread state
    std::string csv = io::sweepCsvHeader(plan.variedPaths());
    runSweep(plan, 0, plan.runCount(), jobs, StopToken::none(),
             [&](std::span<const SweepRun> chunk) {
                 for (const SweepRun& r : chunk) io::appendSweepRows(csv, r);
             });
    return csv;
}

}  // namespace sa::py
