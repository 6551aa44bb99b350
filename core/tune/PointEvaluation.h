#pragma once
/// @file PointEvaluation.h
/// One point of a tuning: the law with given gains run on every training scenario,
/// reduced to the objective and the budgets' figures.

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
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
    /// A training scenario stopped at the step its efforts so far broke a budget
    /// (TuneSettings::stopOverBudget): budgetValues are lower bounds, the broken one above
    /// its limit, and there is no objective.
    OverBudget,
};

/// The status as tuning.csv and the Python module spell it: "ran", "refused", "diverged",
/// "overBudget".
[[nodiscard]] std::string_view toString(PointStatus s);

/// One evaluated point.
struct PointEvaluation {
    std::size_t index = 0;      ///< 0 for the first point evaluated
    bool local = false;         ///< asked for by the local search (LN_COBYLA)
    std::vector<double> gains;  ///< one per searched gain, in the box's order
    PointStatus status = PointStatus::Ran;
    /// The rule broken, the divergence, or where a run stopped over budget ("" when it ran).
    std::string note;
    double objective = 0.0;  ///< aggregated over the training scenarios (Ran only)
    /// Over the training scenarios (Ran; OverBudget: of the runs as far as they went).
    SetFigures figures;
    /// Per budget: the worst value over every joint and training scenario (Ran), or a lower
    /// bound of it (OverBudget: the whole runs would reach at least this much).
    std::vector<double> budgetValues;
    /// True when it ran and met every budget.
    [[nodiscard]] bool feasible(std::span<const Budget> budgets) const;
    /// Σ max(0, value/limit − 1) over the budgets: 0 when every budget is met (Ran), a
    /// lower bound of the whole runs' violation, above 0 (OverBudget).
    [[nodiscard]] double violation(std::span<const Budget> budgets) const;
    /// Ran or OverBudget: it has budget values.
    [[nodiscard]] bool measured() const;
};

/// True when a is the better point: feasible before infeasible, then the lower
/// objective among feasible points, the lower violation among the points measured (Ran
/// or OverBudget, whose violation is a lower bound); a point measured before one that was
/// not; the earlier point on a tie.
[[nodiscard]] bool better(const PointEvaluation& a, const PointEvaluation& b,
                          std::span<const Budget> budgets);

/// Runs law `base.control.controller.kind` with `gains` on every training scenario (the
/// gains written into each) on settings.jobs threads, one thread per scenario. A
/// point whose gains break a cross-field rule is refused without a run. With
/// settings.stopOverBudget each run stops at the step its efforts prove a budget broken
/// (limitsOf()); the point is then OverBudget unless a run diverged. Returns nullopt when
/// `stop` cut the runs short: no figure then.
[[nodiscard]] std::optional<PointEvaluation> evaluatePoint(
    std::span<const Scenario> training, const std::vector<TunedGain>& box,
    const std::vector<double>& gains, const TuneSettings& settings,
    const StopToken& stop = StopToken::none());

}  // namespace sa
