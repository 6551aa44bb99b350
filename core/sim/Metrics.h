#pragma once
/// @file Metrics.h
/// Per-joint performance figures, accumulated online in O(1) per step.

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string_view>

#include "sim/Sample.h"

namespace sa {

/// The figures of one joint.
struct JointMetrics {
    double rmsError = 0.0;  ///< rad, sqrt(mean e²) over the whole run: the paper's "MSTE" (Table I)
    /// rad, max |e| for t ≥ the settle window; none when no sample reached the window
    /// (a 0 would read as perfect tracking)
    std::optional<double> maxErrorAfter;
    /// s, last time |e| exceeded the tolerance (0 if never); none for a diverged run,
    /// which never settled (the runner clears it)
    std::optional<double> settlingTime;
    /// rad, sqrt(mean e²) over t ≥ the settle window: the tracking once the transient is
    /// over; none when no sample reached the window
    std::optional<double> steadyRms;
    double torqueEnergy = 0.0;  ///< N²m²s, ∫ τ² dt of the applied torque
    double chattering = 0.0;    ///< N·m/s, total variation of the applied τ per second
    double maxTorque = 0.0;     ///< N·m, max |τ| applied
    double iae = 0.0;           ///< rad·s, ∫ |e| dt (rectangle rule over the control steps)
    double itae = 0.0;          ///< rad·s², ∫ t |e| dt (the same rule, t of each sample)
};

/// One figure of JointMetrics as every table names it: a column of sweep.csv, a metric of
/// a sweep's --spec or a tuning's --budget, a figure's title.
struct MetricInfo {
    std::string_view name;   ///< the column and the word in a spec or a budget (a literal)
    std::string_view label;  ///< what a title calls it, without the unit
    std::string_view unit;
    bool optional = false;  ///< may be missing (then empty in sweep.csv)
    bool effort = false;    ///< a figure of effort, which a tuning's budget may limit
    std::optional<double> (*get)(const JointMetrics&) = nullptr;
    void (*set)(JointMetrics&, double) = nullptr;
};

/// How many figures metricTable() holds.
inline constexpr std::size_t kMetricCount = 8;

/// The figures sweep.csv reports, in its column order (itae, a figure only a tuning's
/// objective reads, is not among them). The error figures are of the true error, the
/// effort figures of the applied torque (after the actuator).
[[nodiscard]] std::span<const MetricInfo> metricTable();
/// The entry named `name`, or "rms" (Table I's word for rmsError); null when unknown.
[[nodiscard]] const MetricInfo* findMetric(std::string_view name);

/// Accumulates JointMetrics over a run.
class Metrics {
  public:
    /// settleWindow: start of the window for maxErrorAfter; tolerance: rad, for settlingTime.
    Metrics(double settleWindow = 5.0, double tolerance = 0.01);
    void reset();
    /// Adds one control step; dt is the control period the sample's torque was held for.
    void add(const Sample& s, double dt);
    [[nodiscard]] std::array<JointMetrics, 2> joints() const;
    [[nodiscard]] long samples() const { return n_; }
    [[nodiscard]] double settleWindow() const { return window_; }
    [[nodiscard]] double tolerance() const { return tol_; }
    /// Per joint, the efforts so far, which never decrease over a run: Σ|Δτ| (the
    /// chattering before it is divided by the duration), max |τ| and ∫τ² dt.
    [[nodiscard]] const std::array<double, 2>& torqueVariation() const { return tv_; }
    [[nodiscard]] const std::array<double, 2>& maxTorque() const { return maxTau_; }
    [[nodiscard]] const std::array<double, 2>& torqueEnergy() const { return energy_; }

  private:
    double window_, tol_;
    long n_ = 0;
    bool windowReached_ = false;  ///< a sample had t ≥ window_
    double duration_ = 0.0;
    long steadyN_ = 0;  ///< samples with t ≥ window_
    std::array<double, 2> steadyE2_{}, sumE2_{}, sumAbsE_{}, sumTAbsE_{}, maxAfter_{}, lastOut_{},
        energy_{}, tv_{}, maxTau_{}, prevTau_{};
    bool havePrev_ = false;
};

}  // namespace sa
