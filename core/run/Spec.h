#pragma once
/// @file Spec.h
/// A specification a run meets or not, such as `rms<=0.02,chattering<=50`: bounds on
/// the per-joint metrics, each holding on both joints. The fraction of Monte Carlo runs
/// that meet one is the robustness figure of a sweep (with math/ClopperPearson.h).

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/Metrics.h"
#include "sim/Simulation.h"

namespace sa {

/// `METRIC<=LIMIT` or `METRIC>=LIMIT`.
struct SpecBound {
    std::string metric;  ///< a name of metricTable(), or rms
    bool atMost = true;  ///< <= (true) or >=
    double limit = 0.0;
};

/// Every bound must hold on both joints.
struct Spec {
    std::vector<SpecBound> bounds;

    /// True when the run finished and every bound holds on both joints. A diverged or
    /// interrupted run never meets a spec, nor does a figure that does not exist
    /// (maxErrorAfter of a run shorter than its settle window).
    [[nodiscard]] bool metBy(RunStatus status, const std::array<JointMetrics, 2>& joints) const;
    /// The bounds again as text, in the form parseSpec reads.
    [[nodiscard]] std::string text() const;
};

/// How many runs of one controller met a spec.
struct SpecCount {
    std::size_t runs = 0;  ///< runs that ran (refused points are not runs)
    std::size_t met = 0, refused = 0, diverged = 0;
    /// Counts one run: status none for a refused point.
    void add(const Spec& spec, std::optional<RunStatus> status,
             const std::array<JointMetrics, 2>& joints);
};

/// Parses comma-separated bounds into out. Returns why a bound is refused (the bound
/// quoted: an unknown metric, a missing operator, a limit that is not a finite
/// number), or none.
[[nodiscard]] std::optional<std::string> parseSpec(std::string_view text, Spec& out);

}  // namespace sa
