#pragma once
/// @file Tuner.h
/// The tuning of one law's gains: a global search, then a local one, both by NLopt,
/// under the budgets as inequality constraints (docs/cli.md, `slidingarm tune`).

#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "tune/PointEvaluation.h"

namespace sa {

/// What a tuning found.
struct TuneResult {
    ControllerKind controller{};
    std::vector<TunedGain> box;
    /// Every point evaluated, in order; the first is the scenario's own gains.
    std::vector<PointEvaluation> evaluations;
    /// The best of them (better()): feasible when any point met the budgets, else
    /// the closest point measured; nullopt when no point was measured at all. When that
    /// closest point stopped over budget it is run again to its end, so its figures are the
    /// whole runs' (its status then Ran, or Diverged).
    std::optional<PointEvaluation> best;
    int interruptedBy = 0;   ///< the signal that stopped the search early, or 0
    bool stopped = false;    ///< the caller's Cancel (StopToken::kCancelled) ended it early
    bool converged = false;  ///< the convergence window ended the local search (Tuner.h)
    /// True when the best point meets every budget.
    [[nodiscard]] bool budgetMet(std::span<const Budget> budgets) const {
        return best && best->feasible(budgets);
    }
};

/// Called after every evaluation with it and the best point so far.
using TuneProgress = std::function<void(const PointEvaluation& last, const PointEvaluation& best)>;
/// Asked after every evaluation; true ends the search before the next one, as a Cancel does.
using TuneStop = std::function<bool()>;

/// Tunes law k on the training scenarios (validated, each carrying the law's hand-tuned
/// gains, which are the first point evaluated).
///
/// The search runs in the unit cube of searchBox(k): NLopt's GN_ISRES (a constrained
/// evolution strategy seeded with settings.seed) for 70 % of settings.evaluations, then
/// LN_COBYLA from the best point for the rest, restarted from the best point each time
/// its trust region shrinks below 10⁻⁶ as long as the last pass improved on it (so a
/// search may end before settings.evaluations). Each budget b is the constraint value/limit − 1 ≤
/// 0, and one more constraint is violated by a point that was refused or diverged; the searches see
/// log(objective). A point stopped over budget (settings.stopOverBudget) has no objective, which
/// the searches see as one worse than any run gives, as for a refused or diverged point, and its
/// budgets' lower bounds as their constraint values: above 0 for the one broken, so the search
/// learns by how much at least. NLopt asks for one point at a time; the point's training
/// scenarios run on settings.jobs threads, so the result depends on the seed alone, not on the
/// number of threads.
///
/// Convergence (settings.convergenceWindow > 0): each phase ends once hasConverged() holds on
/// the best feasible objective over that phase's evaluations (the window counted from the
/// phase's first evaluation or its first feasible point, whichever is later). In the global
/// phase it hands over to the local search early; in the local phase it ends the search, and
/// converged is set. A phase without a feasible point runs to its share of the cap.
/// Once `stop` is requested the runs of the point stop at their next step and the search ends,
/// keeping what was evaluated: interruptedBy gets a signal as the reason, stopped a Cancel.
[[nodiscard]] TuneResult tune(ControllerKind k, std::span<const Scenario> training,
                              const TuneSettings& settings, const TuneProgress& progress,
                              const StopToken& stop);
/// tune() to the end of its evaluations.
[[nodiscard]] TuneResult tune(ControllerKind k, std::span<const Scenario> training,
                              const TuneSettings& settings, const TuneProgress& progress = {});
/// tune() that ends, as at a Cancel, once `stop` says so after an evaluation.
[[nodiscard]] TuneResult tune(ControllerKind k, std::span<const Scenario> training,
                              const TuneSettings& settings, const TuneProgress& progress,
                              const TuneStop& stop);

}  // namespace sa
