#pragma once
/// @file StudySummary.h
/// What a study's rows say, law by law: the spread of its searches over the seeds, its
/// figures on the validation and stress sets, its place in a ranking that ties laws no
/// test separates, and its front of tracking against chattering.

#include <cstddef>
#include <optional>
#include <vector>

#include "math/Ranking.h"
#include "study/StudyRecords.h"

namespace sa {

/// A searched law's figures over one set, across its seeds and the set's scenarios.
struct SetSummary {
    std::size_t runs = 0;  ///< scenarios × seeds
    std::size_t held = 0;  ///< runs on which every budget held
    std::size_t diverged = 0;
    double meanObjective = 0.0;  ///< over the runs that finished (NaN when none did)
    double medianObjective = 0.0;
    double meanSteadyRms = 0.0;   ///< rad, both joints
    double meanRms = 0.0;         ///< rad, both joints, the whole run
    double meanSettling = 0.0;    ///< s, the later joint (NaN when a run has none)
    double meanChattering = 0.0;  ///< N·m/s, the worse joint
    double maxTorque = 0.0;       ///< N·m, the worst run's worse joint
};

/// One law over its seeds.
struct LawSummary {
    ControllerKind law{};
    /// The seeds' training objectives (the searches' best points that ran).
    std::size_t searches = 0, searchesMet = 0, converged = 0;
    double meanObjective = 0.0, sdObjective = 0.0, bestObjective = 0.0, worstObjective = 0.0;
    std::size_t evaluationsMin = 0, evaluationsMax = 0, cap = 0;
    std::size_t overBudget = 0, evaluations = 0;  ///< over all its seed searches
    /// The search with the lowest training objective among those meeting the budget (or
    /// the lowest of all): its gains are the law's tuned gains.
    std::size_t bestTask = 0;
    SetSummary validation, stress;
    std::size_t place = 0;        ///< in the validation ranking, 1 = best
    std::size_t stressPlace = 0;  ///< in the stress ranking
};

/// One point of a law's front: its validation figures at one chattering limit.
struct FrontPoint {
    ControllerKind law{};
    double limit = 0.0;       ///< N·m/s, the chattering limit searched under
    double chattering = 0.0;  ///< N·m/s, mean over validation of the worse joint
    /// The study's objective (by default the steady RMS, rad), mean over validation
    double tracking = 0.0;
    bool budgetMet = false;      ///< the search met its budget on training
    bool onFront = false;        ///< non-dominated among the law's points
    bool onCommonFront = false;  ///< non-dominated among every law's points
};

struct StudySummary {
    std::vector<LawSummary> laws;  ///< in the study's order of laws
    Ranking validationRanking, stressRanking;
    std::vector<FrontPoint> fronts;  ///< per law, in rising limit
    /// The value a diverged run counts as in the ranking: worse than any that finished.
    static constexpr double kDivergedObjective = 1.0e3;
};

/// Summarises complete rows (every task of the plan) of `laws`; level for the tests.
/// Throws std::invalid_argument when a law has no seed search, or the seeds' scenario
/// rows differ in number (the pairs need the same observations).
[[nodiscard]] StudySummary summarizeStudy(const StudyRecords& records,
                                          const std::vector<ControllerKind>& laws, double level);

}  // namespace sa
