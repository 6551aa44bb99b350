#pragma once
/// @file StudySettings.h
/// What a study is told: the laws, the seeds, the budget, the objective, the envelope and
/// the sizes of its sets (docs/study.md). Every default is written here once; the command
/// line, the report and the Python module read them from here.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "control/ControllerRegistry.h"
#include "study/Envelope.h"
#include "tune/TuneSpec.h"

namespace sa {

/// The budget a study holds every law to when none is given: the paper's torques stay
/// under 20 N·m with chattering of 6–57 N·m/s.
inline constexpr std::string_view kDefaultStudyBudget = "maxTorque<=25,chattering<=30";

/// Everything a study does besides its scenario.
struct StudySettings {
    std::vector<ControllerKind> controllers;
    /// Searches per law, seeded firstSeed, firstSeed + 1, ...
    std::size_t seeds = 5;
    std::uint64_t firstSeed = 1;
    /// The tracking figure minimised and compared: the RMS error after loop.settleWindow,
    /// which the transient does not swamp.
    TuneObjective objective = TuneObjective::SteadyRms;
    /// How the training scenarios' objectives become one: the worst of them by default, so
    /// the gains are chosen for the whole envelope, not its average.
    TuneAggregate aggregate = TuneAggregate::Max;
    /// Held on every joint of every training scenario (the worst case).
    std::vector<Budget> budgets;
    std::string budgetText;
    /// The search's cap: this many evaluations per tuned gain, so a law with seven gains
    /// gets 3.5 times the evaluations of one with two.
    std::size_t evaluationsPerGain = 60;
    /// A search ends once its best objective has not improved by convergenceTolerance
    /// (relative) over this many evaluations.
    std::size_t convergenceWindow = 60;
    double convergenceTolerance = 1e-3;
    Envelope envelope;
    /// Scenarios drawn inside the envelope (validation) and outside it (stress).
    std::size_t validationCount = 16;
    std::size_t stressCount = 8;
    /// The seed of those draws (and of their noise streams).
    std::uint64_t drawSeed = 1;
    /// The chattering limits of the Pareto fronts (N·m/s), each a search of seed firstSeed
    /// with the budget's chattering limit replaced; the budget's own limit is one of them.
    std::vector<double> frontLimits;
    /// The significance level of the paired comparisons (Holm-corrected).
    double level = 0.05;
    /// Threads for one point's training scenarios; 0: one per core.
    std::size_t jobs = 0;
    bool quick = false;

    /// The evaluation cap of law k.
    [[nodiscard]] std::size_t evaluationCap(ControllerKind k) const;
    /// The tuner's settings for law k at seed `seed` and chattering limit `chattering`
    /// (NaN: the budget's own).
    [[nodiscard]] TuneSettings tuneSettings(ControllerKind k, std::uint64_t seed,
                                            double chattering) const;
    /// The chattering limit of the budget, or NaN when the budget has none.
    [[nodiscard]] double budgetChattering() const;
};

/// The settings of a study of base with every default in place; `quick` makes it small
/// enough for a first look (2 seeds, 25 evaluations per gain, a window of 30, 8
/// validation and 4 stress scenarios, 3 front limits). The fronts' limits are the
/// budget's chattering limit times 1/4, 1/2, 1, 2 and 4 (quick: 1/2, 1 and 2; none when
/// the budget limits no chattering).
[[nodiscard]] StudySettings defaultStudySettings(const Scenario& base, bool quick);

/// Sets the fronts' limits for the current budget and s.quick (the rule above).
void setDefaultFrontLimits(StudySettings& s);

}  // namespace sa
