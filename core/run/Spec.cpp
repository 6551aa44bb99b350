#include "run/Spec.h"

#include <charconv>
#include <cmath>

#include "params/Number.h"

namespace sa {

namespace {

std::string_view trimmed(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
    return s;
}

std::string quoted(std::string_view s) {
    constexpr std::size_t kShown = 40;  // a refusal stays one readable line
    std::string q(1, '\'');
    q.append(s.substr(0, kShown));
    q.append(s.size() > kShown ? "...'" : "'");
    return q;
}

}  // namespace

const std::vector<std::string_view>& specMetricNames() {
    static const std::vector<std::string_view> names{
        "rms",          "rmsError",  "maxErrorAfter", "settlingTime",
        "torqueEnergy", "chattering", "maxTorque"};
    return names;
}

std::optional<double> specMetric(const JointMetrics& m, std::string_view name) {
    if (name == "rms" || name == "rmsError") return m.rmsError;
    if (name == "maxErrorAfter") return m.maxErrorAfter;
    if (name == "settlingTime") return m.settlingTime;
    if (name == "torqueEnergy") return m.torqueEnergy;
    if (name == "chattering") return m.chattering;
    if (name == "maxTorque") return m.maxTorque;
    return std::nullopt;
}

bool Spec::metBy(RunStatus status, const std::array<JointMetrics, 2>& joints) const {
    if (status != RunStatus::Finished) return false;
    for (const SpecBound& b : bounds)
        for (const JointMetrics& m : joints) {
            const std::optional<double> v = specMetric(m, b.metric);
            if (!v || !(b.atMost ? *v <= b.limit : *v >= b.limit)) return false;
        }
    return true;
}

void SpecCount::add(const Spec& spec, std::optional<RunStatus> status,
                    const std::array<JointMetrics, 2>& joints) {
    if (!status) {
        ++refused;
        return;
    }
    ++runs;
    if (*status == RunStatus::Diverged) ++diverged;
    if (spec.metBy(*status, joints)) ++met;
}

std::string Spec::text() const {
    std::string out;
    for (const SpecBound& b : bounds) {
        if (!out.empty()) out += ',';
        out += b.metric;
        out += b.atMost ? "<=" : ">=";
        appendNumber(out, b.limit, NumberForm::Shortest);
    }
    return out;
}

std::optional<std::string> parseSpec(std::string_view text, Spec& out) {
    Spec spec;
    std::size_t start = 0;
    for (;;) {
        const std::size_t comma = text.find(',', start);
        const std::string_view item =
            trimmed(text.substr(start, comma == std::string_view::npos ? comma : comma - start));
        if (item.empty()) return "an empty bound; give METRIC<=X or METRIC>=X, comma-separated";
        const std::size_t op = item.find_first_of("<>");
        if (op == std::string_view::npos || op + 1 >= item.size() || item[op + 1] != '=')
            return "bound " + quoted(item) + " has no <= or >=";
        SpecBound b;
        b.metric = std::string(trimmed(item.substr(0, op)));
        b.atMost = item[op] == '<';
        bool known = false;
        for (const std::string_view n : specMetricNames()) known = known || n == b.metric;
        if (!known) {
            std::string why = "bound " + quoted(item);
            why.append(": unknown metric ").append(quoted(b.metric)).append("; one of ");
            for (const std::string_view n : specMetricNames())
                why.append(n).append(n == specMetricNames().back() ? "" : ", ");
            return why;
        }
        const std::string_view number = trimmed(item.substr(op + 2));
        const auto [end, ec] =
            std::from_chars(number.data(), number.data() + number.size(), b.limit);
        if (ec != std::errc{} || end != number.data() + number.size() || !std::isfinite(b.limit))
            return "bound " + quoted(item) + ": the limit is not a finite number";
        spec.bounds.push_back(std::move(b));
        if (comma == std::string_view::npos) break;
        start = comma + 1;
    }
    out = std::move(spec);
    return std::nullopt;
}

}  // namespace sa
