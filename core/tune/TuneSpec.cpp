#include "tune/TuneSpec.h"

#include <array>
#include <limits>

#include "sim/MetricBound.h"

namespace sa {

namespace {

constexpr std::array<std::string_view, 4> kObjectives{"rms", "iae", "itae", "steadyRms"};
constexpr std::array<std::string_view, 2> kAggregates{"mean", "max"};
constexpr std::array<std::string_view, 3> kBudgetMetrics{"chattering", "maxTorque", "torqueEnergy"};

template <class E, std::size_t N>
bool parseName(const std::array<std::string_view, N>& names, std::string_view s, E& out) {
    for (std::size_t i = 0; i < N; ++i)
        if (names[i] == s) {
            out = static_cast<E>(i);
            return true;
        }
    return false;
}

template <std::size_t N>
std::string_view nameOf(const std::array<std::string_view, N>& names, std::size_t i) {
    return i < N ? names[i] : std::string_view("?");
}

std::string joined(std::span<const std::string_view> names) {
    std::string out;
    for (std::string_view n : names) {
        if (!out.empty()) out += ", ";
        out += n;
    }
    return out;
}

}  // namespace

std::string_view toString(TuneObjective o) {
    return nameOf(kObjectives, static_cast<std::size_t>(o));
}
std::string_view toString(TuneAggregate a) {
    return nameOf(kAggregates, static_cast<std::size_t>(a));
}
std::string_view toString(BudgetMetric m) {
    return nameOf(kBudgetMetrics, static_cast<std::size_t>(m));
}
std::span<const std::string_view> objectiveNames() {
    return kObjectives;
}
std::span<const std::string_view> budgetMetricNames() {
    return kBudgetMetrics;
}
bool parseObjective(std::string_view s, TuneObjective& out) {
    return parseName(kObjectives, s, out);
}
bool parseAggregate(std::string_view s, TuneAggregate& out) {
    return parseName(kAggregates, s, out);
}
bool parseBudgetMetric(std::string_view s, BudgetMetric& out) {
    return parseName(kBudgetMetrics, s, out);
}

std::optional<std::vector<Budget>> parseBudgets(std::string_view text, std::string* error) {
    std::vector<Budget> out;
    const auto fail = [&](std::string_view part, const std::string& why) {
        if (error) {
            error->assign(1, '\'');
            error->append(part);
            error->append("': ");
            error->append(why);
        }
        return std::nullopt;
    };
    const std::vector<MetricBoundText> parts = splitMetricBounds(text);
    if (parts.size() == 1 && parts.front().text.empty())
        return fail(text, "no budget; give metric<=limit");
    for (const MetricBoundText& part : parts) {
        if (part.atMost != true) return fail(part.text, "must read metric<=limit");
        Budget b;
        if (!parseBudgetMetric(part.name, b.metric)) {
            std::string why = "unknown metric '";
            why += part.name;
            why += "'; one of ";
            why += joined(kBudgetMetrics);
            return fail(part.text, why);
        }
        for (const Budget& seen : out)
            if (seen.metric == b.metric) return fail(part.text, "the metric is limited twice");
        if (!part.limit || !(*part.limit > 0.0))
            return fail(part.text, "the limit must be a finite number greater than 0");
        b.limit = *part.limit;
        out.push_back(b);
    }
    return out;
}

double objectiveOf(TuneObjective o, const JointMetrics& m) {
    switch (o) {
        case TuneObjective::Rms:
            return m.rmsError;
        case TuneObjective::Iae:
            return m.iae;
        case TuneObjective::Itae:
            return m.itae;
        case TuneObjective::SteadyRms:
            // Missing only before loop.settleWindow, which `tune` refuses up front.
            return m.steadyRms.value_or(std::numeric_limits<double>::infinity());
    }
    return m.rmsError;
}

double budgetValueOf(BudgetMetric b, const JointMetrics& m) {
    // The budget's metrics are figures of effort of the metric table, by the same names,
    // and none of them is ever missing.
    return findMetric(toString(b))->get(m).value_or(0.0);
}

RunLimits limitsOf(std::span<const Budget> budgets) {
    RunLimits out;
    for (const Budget& b : budgets) {
        switch (b.metric) {
            case BudgetMetric::Chattering:
                out.chattering = b.limit;
                break;
            case BudgetMetric::MaxTorque:
                out.maxTorque = b.limit;
                break;
            case BudgetMetric::TorqueEnergy:
                out.torqueEnergy = b.limit;
                break;
        }
    }
    return out;
}

double budgetValueOf(BudgetMetric b, const EffortBounds& m) {
    switch (b) {
        case BudgetMetric::Chattering:
            return m.chattering;
        case BudgetMetric::MaxTorque:
            return m.maxTorque;
        case BudgetMetric::TorqueEnergy:
            return m.torqueEnergy;
    }
    return m.maxTorque;
}

}  // namespace sa
