#pragma once
/// @file TuneSpec.h
/// What a tuning minimises and under which budget: the objective over the training
/// scenarios, how their figures are aggregated, and the limits on effort.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "run/RunLimits.h"
#include "sim/Metrics.h"

namespace sa {

/// The tracking figure a tuning minimises, per scenario the mean over both joints.
enum class TuneObjective {
    Rms,   ///< "rms": RMS error, rad (Table I's figure)
    Iae,   ///< "iae": ∫|e| dt, rad·s
    Itae,  ///< "itae": ∫t|e| dt, rad·s²
    /// "steadyRms": RMS error over t ≥ loop.settleWindow, rad: the tracking after the
    /// transient, which the whole-run RMS hardly sees (docs/cli.md)
    SteadyRms,
};

/// How the training scenarios' objectives become one number.
enum class TuneAggregate {
    Mean,  ///< "mean": the average over the training scenarios
    Max,   ///< "max": the worst training scenario
};

/// A figure of effort a budget may limit.
enum class BudgetMetric {
    Chattering,    ///< "chattering": total variation of τ per second, N·m/s
    MaxTorque,     ///< "maxTorque": max |τ|, N·m
    TorqueEnergy,  ///< "torqueEnergy": ∫τ² dt, N²m²s
};

/// "metric <= limit", to hold on every joint of every training scenario.
struct Budget {
    BudgetMetric metric = BudgetMetric::MaxTorque;
    double limit = 0.0;
};

/// Everything the search is told besides the controller and the scenarios.
struct TuneSettings {
    TuneObjective objective = TuneObjective::Rms;
    TuneAggregate aggregate = TuneAggregate::Mean;
    std::vector<Budget> budgets;
    std::size_t evaluations = 2000;  ///< at most this many points are evaluated
    std::uint64_t seed = 1;
    std::size_t jobs = 0;  ///< threads for one point's training scenarios; 0: one per core
    /// A run stops at the step its efforts so far prove a budget broken, and its point is
    /// OverBudget (PointEvaluation.h); false: every run goes to its end.
    bool stopOverBudget = true;
    /// The search ends once the best feasible objective has not improved by more than
    /// convergenceTolerance (relative) over this many evaluations (Tuner.h); 0: off, the
    /// search runs to its cap.
    std::size_t convergenceWindow = 0;
    double convergenceTolerance = 1e-3;
};

[[nodiscard]] std::string_view toString(TuneObjective o);
[[nodiscard]] std::string_view toString(TuneAggregate a);
[[nodiscard]] std::string_view toString(BudgetMetric m);
[[nodiscard]] std::span<const std::string_view> objectiveNames();
[[nodiscard]] std::span<const std::string_view> budgetMetricNames();
bool parseObjective(std::string_view s, TuneObjective& out);
bool parseAggregate(std::string_view s, TuneAggregate& out);
bool parseBudgetMetric(std::string_view s, BudgetMetric& out);

/// Parses "metric<=limit[,metric<=limit...]" (spaces allowed around the parts, each
/// metric at most once, limits finite and positive); nullopt and *error naming the
/// part that is wrong.
std::optional<std::vector<Budget>> parseBudgets(std::string_view text, std::string* error);

/// The limits a run stops at for these budgets (RunLimits.h): each budget's limit.
[[nodiscard]] RunLimits limitsOf(std::span<const Budget> budgets);

/// The objective's figure of one joint.
[[nodiscard]] double objectiveOf(TuneObjective o, const JointMetrics& m);
/// The budget metric's figure of one joint.
[[nodiscard]] double budgetValueOf(BudgetMetric b, const JointMetrics& m);
/// The budget metric's lower bound of one joint, from a run stopped at a limit.
[[nodiscard]] double budgetValueOf(BudgetMetric b, const EffortBounds& m);

}  // namespace sa
