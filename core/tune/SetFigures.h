#pragma once
/// @file SetFigures.h
/// The figures of one law's gains over a set of scenarios, as the fair table shows them
/// and the budgets limit them.

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string>

#include "run/Runner.h"
#include "tune/TuneSpec.h"

namespace sa {

/// One set's figures. The efforts are the worst joint of the worst scenario: the
/// figures a budget limits.
struct SetFigures {
    std::size_t runs = 0;
    std::size_t diverged = 0;
    std::string divergence;       ///< the first diverged run's message
    double objective = 0.0;       ///< the aggregate of the per-scenario objectives
    std::array<double, 2> rms{};  ///< rad, RMS error per joint, the mean over the scenarios
    /// rad, max |e| after loop.settleWindow over joints and scenarios; none when a run
    /// has none (it diverged, or ended before the window)
    std::optional<double> maxErrorLate;
    double chattering = 0.0;    ///< N·m/s
    double maxTorque = 0.0;     ///< N·m
    double torqueEnergy = 0.0;  ///< N²m²s, ∫τ² dt

    /// The worst value of budget metric b.
    [[nodiscard]] double worst(BudgetMetric b) const;
};

/// The per-scenario objective: the mean of the objective's figure over both joints.
[[nodiscard]] double scenarioObjective(TuneObjective o, const RunResult& r);

/// The figures of the runs of one set (at least one run).
[[nodiscard]] SetFigures summarize(std::span<const RunResult> runs, TuneObjective objective,
                                   TuneAggregate aggregate);

}  // namespace sa
