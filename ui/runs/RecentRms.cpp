#include "runs/RecentRms.h"

#include <algorithm>
#include <cmath>

namespace sa::ui {

std::optional<std::array<double, 2>> recentRms(std::span<const Sample> samples, double seconds) {
    if (samples.empty()) return std::nullopt;
    const double from = samples.back().t - seconds;
    const auto first = std::lower_bound(samples.begin(), samples.end(), from,
                                        [](const Sample& s, double t) { return s.t < t; });
    std::array<double, 2> sum{};
    for (auto it = first; it != samples.end(); ++it)
        for (int j = 0; j < 2; ++j) sum[j] += it->e[j] * it->e[j];
    const double n = double(samples.end() - first);
    return std::array<double, 2>{std::sqrt(sum[0] / n), std::sqrt(sum[1] / n)};
}

}  // namespace sa::ui
