#include "run/Spec.h"

#include "params/Number.h"
#include "sim/MetricBound.h"

namespace sa {

namespace {

std::string quoted(std::string_view s) {
    constexpr std::size_t kShown = 40;  // a refusal stays one readable line
    std::string q(1, '\'');
    q.append(s.substr(0, kShown));
    q.append(s.size() > kShown ? "...'" : "'");
    return q;
}

}  // namespace

bool Spec::metBy(RunStatus status, const std::array<JointMetrics, 2>& joints) const {
    if (status != RunStatus::Finished) return false;
    for (const SpecBound& b : bounds)
        for (const JointMetrics& m : joints) {
            const MetricInfo* metric = findMetric(b.metric);
            const std::optional<double> v = metric ? metric->get(m) : std::nullopt;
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
    for (const MetricBoundText& part : splitMetricBounds(text)) {
        if (part.text.empty())
            return "an empty bound; give METRIC<=X or METRIC>=X, comma-separated";
        if (!part.atMost) return "bound " + quoted(part.text) + " has no <= or >=";
        if (!part.metric) {
            std::string why = "bound " + quoted(part.text);
            why.append(": unknown metric ").append(quoted(part.name)).append("; one of rms");
            for (const MetricInfo& m : metricTable()) why.append(", ").append(m.name);
            return why;
        }
        if (!part.limit) return "bound " + quoted(part.text) + ": the limit is not a finite number";
        spec.bounds.push_back({std::string(part.name), *part.atMost, *part.limit});
    }
    out = std::move(spec);
    return std::nullopt;
}

}  // namespace sa
