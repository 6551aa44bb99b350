#pragma once
/// @file MetricBound.h
/// The text of bounds on per-joint metrics, `NAME<=X,NAME>=X,...`, as a sweep's --spec
/// and a tuning's --budget write them: split into its parts, each part into its metric,
/// its operator and its limit. What a part may say (which operators, which limits) and
/// how a refusal reads is the caller's: a spec and a budget word theirs differently.

#include <optional>
#include <string_view>
#include <vector>

#include "sim/Metrics.h"

namespace sa {

/// One comma-separated part of a list of bounds, read but not yet judged.
struct MetricBoundText {
    std::string_view text;  ///< the part, without the blanks around it
    std::string_view name;  ///< before the operator, without blanks; the part when none
    const MetricInfo* metric = nullptr;  ///< the table's entry for name; null when unknown
    std::optional<bool> atMost;          ///< <= (true) or >= (false); none without either
    std::optional<double> limit;         ///< the number after the operator when it is finite
};

/// The parts of text between its commas, in order; an empty text or an empty part (a
/// trailing comma) gives a part with empty text.
[[nodiscard]] std::vector<MetricBoundText> splitMetricBounds(std::string_view text);

}  // namespace sa
