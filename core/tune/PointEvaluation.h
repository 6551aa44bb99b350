#pragma once
/// @file PointEvaluation.h
/// One point of a tuning: the law with given gains run on every training scenario,
/// reduced to the objective and the budgets' figures.

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "run/Runner.h"
#include "tune/SearchBox.h"
#include "tune/SetFigures.h"
#include "tune/TuneSpec.h"

namespace sa {

/// What became of a point.
enum class PointStatus {
    Ran,       ///< every training scenario ran to its end
    Refused,   ///< the gains break a cross-field rule (α > β, ...): nothing was simulated
    Diverged,  ///< a training scenario diverged
};

/// One evaluated point.
struct PointEvaluation {
    std::size_t index = 0;      ///< 0 for the first point evaluated
    bool local = false;         ///< asked for by the local search (LN_COBYLA)
    std::vector<double> gains;  ///< one per searched gain, in the box's order
    PointStatus status = PointStatus::Ran;
    std::string note;        ///< the rule broken, or the divergence ("" when it ran)
    double objective = 0.0;  ///< aggregated over the training scenarios (Ran only)
    SetFigures figures;      ///< over the training scenarios (Ran only)
    /// Per budget: the worst value over every joint and training scenario (Ran only).
    std::vector<double> budgetValues;
    /// True when it ran and met every budget.
    [[nodiscard]] bool feasible(std::span<const Budget> budgets) const;
    /// Σ max(0, value/limit − 1) over the budgets: 0 when every budget is met (Ran only).
    [[nodiscard]] double violation(std::span<const Budget> budgets) const;
};

/// True when a is the better point: feasible before infeasible, then the lower
/// objective among feasible points, the lower violation among points that ran; a
/// point that ran before one that did not; the earlier point on a tie.
[[nodiscard]] bool better(const PointEvaluation& a, const PointEvaluation& b,
                          std::span<const Budget> budgets);

/// Runs law `base.control.controller.kind` with `gains` on every training scenario (the
/// gains written into each) on settings.jobs threads, one thread per scenario. A
/// point whose gains break a cross-field rule is refused without a run. Returns
/// nullopt when `stop` cut the runs short: no figure then.
[[nodiscard]] std::optional<PointEvaluation> evaluatePoint(
    std::span<const Scenario> training, const std::vector<TunedGain>& box,
    const std::vector<double>& gains, const TuneSettings& settings,
    const StopToken& stop = StopToken::none());

}  // namespace sa
