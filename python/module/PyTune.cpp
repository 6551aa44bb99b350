#include "PyTune.h"

#include <stdexcept>

#include "control/ExternalLaws.h"
#include "tune/ScenarioSet.h"

namespace sa::py {

namespace {

[[noreturn]] void refuse(const std::string& option, const std::string& why) {
    throw std::invalid_argument(std::string(option).append(": ").append(why));
}

}  // namespace

TuneSettings tuneSettings(const TuneRequest& q) {
    TuneSettings s;
    if (!parseObjective(q.objective, s.objective))
        refuse("objective", "must be rms, steadyRms, iae or itae, not " + q.objective);
    if (!parseAggregate(q.aggregate, s.aggregate))
        refuse("aggregate", "must be mean or max, not " + q.aggregate);
    if (q.budget.empty()) refuse("budget", "is required, e.g. 'chattering<=20,maxTorque<=25'");
    std::string error;
    const auto budgets = parseBudgets(q.budget, &error);
    if (!budgets) refuse("budget", error);
    s.budgets = *budgets;
    if (q.evaluations < 1 || q.evaluations > 1000000)
        refuse("evaluations", "must be a whole number in [1, 1000000]");
    s.evaluations = q.evaluations;
    s.seed = q.seed;
    s.jobs = q.jobs;
    return s;
}

std::vector<TuneResult> tuneLaws(const Scenario& base, const TuneRequest& q) {
    TuneSettings settings = tuneSettings(q);
    std::vector<ControllerKind> kinds;
    for (const std::string& name : q.controllers) {
        ControllerKind k{};
        if (!parseController(name, k))
            refuse("controllers", std::string("unknown controller ")
                                      .append(name)
                                      .append("; one of ")
                                      .append(joinOptions(controllerNames())));
        if (controllerEntry(k).tunableGains().empty())
            refuse("controllers", name + " has no gains the tuning searches");
        kinds.push_back(k);
        // A Python law runs on the calling thread alone, which has Python's thread state.
        if (isExternal(k)) settings.jobs = 1;
    }
    if (kinds.empty()) refuse("controllers", "no law to tune");
    std::string error;
    const auto training = readScenarioSet(q.train, base, kinds, &error);
    if (!training) refuse("train", error);
    std::vector<TuneResult> out;
    for (const ControllerKind k : kinds) out.push_back(tune(k, *training, settings));
    return out;
}

}  // namespace sa::py
