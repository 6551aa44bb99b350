#include "tune/TuneSpec.h"

#include <array>
#include <charconv>
#include <cmath>

namespace sa {

namespace {

constexpr std::array<std::string_view, 3> kObjectives{"rms", "iae", "itae"};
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

std::string_view trimmed(std::string_view s) {
    while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
    while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
    return s;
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
std::span<const std::string_view> aggregateNames() {
    return kAggregates;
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
    if (trimmed(text).empty()) return fail(text, "no budget; give metric<=limit");
    while (true) {
        const std::size_t comma = text.find(',');
        const std::string_view part = trimmed(text.substr(0, comma));
        const std::size_t le = part.find("<=");
        if (le == std::string_view::npos) return fail(part, "must read metric<=limit");
        const std::string_view name = trimmed(part.substr(0, le));
        const std::string_view number = trimmed(part.substr(le + 2));
        Budget b;
        if (!parseBudgetMetric(name, b.metric)) {
            std::string why = "unknown metric '";
            why += name;
            why += "'; one of ";
            why += joined(kBudgetMetrics);
            return fail(part, why);
        }
        for (const Budget& seen : out)
            if (seen.metric == b.metric) return fail(part, "the metric is limited twice");
        const auto [end, ec] =
            std::from_chars(number.data(), number.data() + number.size(), b.limit);
        if (ec != std::errc{} || end != number.data() + number.size() || !std::isfinite(b.limit) ||
            !(b.limit > 0.0))
            return fail(part, "the limit must be a finite number greater than 0");
        out.push_back(b);
        if (comma == std::string_view::npos) break;
        text.remove_prefix(comma + 1);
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
    }
    return m.rmsError;
}

double budgetValueOf(BudgetMetric b, const JointMetrics& m) {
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
