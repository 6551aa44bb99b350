#include "tune/Tuner.h"

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "tune/Convergence.h"

namespace sa {

namespace {

constexpr double kGlobalShare = 0.7;
/// What the searches see for a point that has no objective (refused or diverged):
/// worse than any tracking error a finished run gives (log of 10⁶).
constexpr double kNoObjective = 13.8;

/// The evaluations of one tuning as NLopt's callbacks reach them: NLopt asks for the
/// objective of a point and then for each constraint at the same point, so a point
/// is evaluated once and its figures kept until NLopt moves on.
class Search {
  public:
    Search(ControllerKind k, std::span<const Scenario> training, const TuneSettings& settings,
           const TuneProgress& progress, const StopToken& stop)
        : training_(training), settings_(settings), progress_(progress), stop_(stop) {
        result_.controller = k;
        result_.box = searchBox(k);
        result_.evaluations.reserve(settings.evaluations);  // keeps current_ in place
    }

    TuneResult run() {
        const std::size_t n = result_.box.size();
        std::vector<double> start(n), hand(n);
        for (std::size_t i = 0; i < n; ++i) {
            const TunedGain& g = result_.box[i];
            hand[i] = std::clamp(g.field.get(training_.front()), g.lo, g.hi);
            start[i] = g.unitOf(hand[i]);
        }
        const auto global = static_cast<std::size_t>(
            std::ceil(kGlobalShare * static_cast<double>(settings_.evaluations)));
        nlopt::srand(settings_.seed);
        limit_ = std::min(global, settings_.evaluations);
        try {
            (void)at(start, &hand);  // the hand-tuned point first, whatever ISRES draws
        } catch (const nlopt::forced_stop&) {
            return std::move(result_);  // interrupted before the first point
        }
        optimize(nlopt::GN_ISRES, start);
        limit_ = settings_.evaluations;
        phaseStart_ = used();
        converged_ = false;
        // The local search again from the best point while it improves on it and
        // evaluations remain: a fresh trust region after one has shrunk.
        while (result_.best && result_.interruptedBy == 0 && !result_.stopped && !converged_ &&
               used() < limit_) {
            const std::size_t bestBefore = result_.best->index;
            std::vector<double> from(n);
            for (std::size_t i = 0; i < n; ++i)
                from[i] = result_.box[i].unitOf(result_.best->gains[i]);
            optimize(nlopt::LN_COBYLA, from);
            if (result_.best->index == bestBefore) break;
        }
        result_.converged = converged_;
        if (result_.best && result_.best->status == PointStatus::OverBudget) wholeBest();
        return std::move(result_);
    }

  private:
    [[nodiscard]] std::size_t used() const { return result_.evaluations.size(); }

    // The best point, stopped over budget, run again to its end: whole figures for the
    // closest point when none met the budgets. Kept as it was when a stop cuts the runs.
    void wholeBest() {
        TuneSettings whole = settings_;
        whole.stopOverBudget = false;
        std::optional<PointEvaluation> e =
            evaluatePoint(training_, result_.box, result_.best->gains, whole, stop_);
        if (!e) return;
        e->index = result_.best->index;
        e->local = result_.best->local;
        result_.best = std::move(*e);
    }

    // True once the phase's best feasible objective stopped improving (convergenceWindow).
    [[nodiscard]] bool phaseConverged() const {
        const std::size_t window = settings_.convergenceWindow;
        if (window == 0) return false;
        const std::span<const double> phase =
            std::span<const double>(bestFeasible_).subspan(phaseStart_);
        return hasConverged(phase, window, settings_.convergenceTolerance);
    }

    void optimize(nlopt::algorithm algorithm, std::vector<double> x) {
        local_ = algorithm == nlopt::LN_COBYLA;
        nlopt::opt opt(algorithm, static_cast<unsigned>(x.size()));
        opt.set_lower_bounds(std::vector<double>(x.size(), 0.0));
        opt.set_upper_bounds(std::vector<double>(x.size(), 1.0));
        opt.set_min_objective(&Search::objective, this);
        constraints_.clear();
        constraints_.reserve(settings_.budgets.size() + 1);
        for (std::size_t i = 0; i <= settings_.budgets.size(); ++i)
            constraints_.push_back({this, i});
        for (Constraint& c : constraints_)
            opt.add_inequality_constraint(&Search::constraint, &c, 0.0);
        opt.set_maxeval(static_cast<int>(limit_ - used()) + 1);  // our own count stops first
        if (algorithm == nlopt::LN_COBYLA) {
            opt.set_initial_step(0.05);
            opt.set_xtol_abs(1e-6);
        }
        double f = 0.0;
        try {
            opt.optimize(x, f);
        } catch (const nlopt::forced_stop&) {
            // our evaluation count or a signal: what was evaluated is kept
        } catch (const nlopt::roundoff_limited&) {
            // the local search cannot improve further
        }
    }

    /// The figures of the point x (unit cube), evaluating it when NLopt moved on; at
    /// `exact` gains when given (x is then their image in the cube).
    const PointEvaluation& at(const std::vector<double>& x,
                              const std::vector<double>* exact = nullptr) {
        if (current_ && x == currentX_) return *current_;
        if (used() >= limit_) throw nlopt::forced_stop();
        if (phaseConverged()) {
            converged_ = true;
            throw nlopt::forced_stop();
        }
        if (stop_.requested()) stopNow();
        std::vector<double> gains(x.size());
        for (std::size_t i = 0; i < x.size(); ++i) gains[i] = result_.box[i].at(x[i]);
        if (exact) gains = *exact;
        std::optional<PointEvaluation> e =
            evaluatePoint(training_, result_.box, gains, settings_, stop_);
        if (!e) stopNow();
        e->index = used();
        e->local = local_;
        result_.evaluations.push_back(std::move(*e));
        const PointEvaluation& last = result_.evaluations.back();
        if (!result_.best || better(last, *result_.best, settings_.budgets)) result_.best = last;
        const double before =
            bestFeasible_.empty() ? std::numeric_limits<double>::quiet_NaN() : bestFeasible_.back();
        bestFeasible_.push_back(last.feasible(settings_.budgets) && !(last.objective >= before)
                                    ? last.objective
                                    : before);
        if (progress_) progress_(last, *result_.best);
        current_ = &last;  // the reserve made in the constructor keeps it in place
        currentX_ = x;
        return last;
    }

    // The token's reason, kept: a Cancel or the signal.
    [[noreturn]] void stopNow() {
        if (stop_.reason() == StopToken::kCancelled)
            result_.stopped = true;
        else
            result_.interruptedBy = stop_.reason();
        throw nlopt::forced_stop();
    }

    static double objective(const std::vector<double>& x, std::vector<double>&, void* data) {
        const PointEvaluation& e = static_cast<Search*>(data)->at(x);
        if (e.status != PointStatus::Ran) return kNoObjective;
        return std::log(std::max(e.objective, 1e-300));
    }

    struct Constraint {
        Search* search;
        std::size_t budget;  ///< budgets.size(): the point ran to its end
    };

    static double constraint(const std::vector<double>& x, std::vector<double>&, void* data) {
        const auto* c = static_cast<Constraint*>(data);
        const PointEvaluation& e = c->search->at(x);
        const auto& budgets = c->search->settings_.budgets;
        // A point stopped over budget was neither refused nor diverged: its budgets say how far
        // it is at least.
        if (c->budget == budgets.size()) return e.measured() ? -1.0 : 1.0;
        if (!e.measured()) return 1.0;
        return e.budgetValues[c->budget] / budgets[c->budget].limit - 1.0;
    }

    std::span<const Scenario> training_;
    const TuneSettings& settings_;
    const TuneProgress& progress_;
    const StopToken& stop_;
    TuneResult result_;
    std::size_t limit_ = 0;
    bool local_ = false;
    std::vector<double> bestFeasible_;  ///< the best feasible objective after each evaluation
    std::size_t phaseStart_ = 0;        ///< the first evaluation of the phase running
    bool converged_ = false;            ///< the phase running has converged
    std::vector<Constraint> constraints_;
    const PointEvaluation* current_ = nullptr;
    std::vector<double> currentX_;
};

}  // namespace

TuneResult tune(ControllerKind k, std::span<const Scenario> training, const TuneSettings& settings,
                const TuneProgress& progress, const StopToken& stop) {
    if (training.empty()) throw std::invalid_argument("tune: no training scenario");
    if (settings.evaluations < 1) throw std::invalid_argument("tune: evaluations must be >= 1");
    std::vector<Scenario> runs(training.begin(), training.end());
    for (Scenario& s : runs) s.control.controller.kind = k;
    Search search(k, runs, settings, progress, stop);
    return search.run();
}

TuneResult tune(ControllerKind k, std::span<const Scenario> training, const TuneSettings& settings,
                const TuneProgress& progress) {
    return tune(k, training, settings, progress, StopToken::none());
}

TuneResult tune(ControllerKind k, std::span<const Scenario> training, const TuneSettings& settings,
                const TuneProgress& progress, const TuneStop& stop) {
    StopToken token;
    if (stop && stop()) token.request();
    return tune(
        k, training, settings,
        [&](const PointEvaluation& last, const PointEvaluation& best) {
            if (progress) progress(last, best);
            if (stop && stop()) token.request();
        },
        token);
}

}  // namespace sa
