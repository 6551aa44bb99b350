#include "sim/MetricBound.h"

#include <charconv>
#include <cmath>

namespace sa {

namespace {

std::string_view trimmed(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
    return s;
}

MetricBoundText readPart(std::string_view part) {
    MetricBoundText b;
    b.text = trimmed(part);
    b.name = b.text;
    const std::size_t op = b.text.find_first_of("<>");
    if (op == std::string_view::npos || op + 1 >= b.text.size() || b.text[op + 1] != '=') return b;
    b.name = trimmed(b.text.substr(0, op));
    b.metric = findMetric(b.name);
    b.atMost = b.text[op] == '<';
    const std::string_view number = trimmed(b.text.substr(op + 2));
    double v = 0.0;
    const auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), v);
    if (ec == std::errc{} && end == number.data() + number.size() && std::isfinite(v)) b.limit = v;
    return b;
}

}  // namespace

std::vector<MetricBoundText> splitMetricBounds(std::string_view text) {
    std::vector<MetricBoundText> parts;
    for (;;) {
        const std::size_t comma = text.find(',');
        parts.push_back(readPart(text.substr(0, comma)));
        if (comma == std::string_view::npos) break;
        text.remove_prefix(comma + 1);
    }
    return parts;
}

}  // namespace sa
