#pragma once
/// @file StudyRecords.h
/// What a study measured, as plain rows: one per search and one per scenario a searched
/// law was run on. A whole study and the merge of its shards write the same rows and build
/// the same report from them, so they agree to the byte (docs/study.md).

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "control/ControllerRegistry.h"

namespace sa {

/// Which search a task is: one of the seeds under the budget, or a front's point (seed
/// firstSeed, the budget's chattering limit replaced).
enum class SearchKind { Seed, Front };

/// The sets a searched law is run on.
enum class StudySet { Validation, Stress };

/// One search's outcome on its training envelope.
struct SearchRecord {
    std::size_t task = 0;
    SearchKind kind = SearchKind::Seed;
    ControllerKind law{};
    std::uint64_t seed = 0;
    double chatteringLimit = 0.0;  ///< N·m/s, the limit searched under (NaN: none)
    /// The best point's aggregated training objective; NaN when no point ran to its end.
    double objective = 0.0;
    bool budgetMet = false;  ///< the best point met every budget on every training scenario
    std::size_t evaluations = 0;
    std::size_t cap = 0;
    bool converged = false;      ///< the convergence window ended it before the cap
    std::size_t overBudget = 0;  ///< points stopped once a budget broke
    std::size_t refused = 0, diverged = 0;
    std::vector<double> gains;  ///< the best point's, in the search box's order
};

/// One scenario of a set run with a search's gains.
struct ScenarioRecord {
    std::size_t task = 0;
    StudySet set = StudySet::Validation;
    std::size_t scenario = 0;  ///< index in its set
    bool diverged = false;
    double objective = 0.0;             ///< the study's objective, the mean over both joints
    std::array<double, 2> steadyRms{};  ///< rad (NaN when missing)
    std::array<double, 2> rms{};        ///< rad, over the whole run
    std::array<double, 2> settling{};   ///< s (NaN when missing)
    double chattering = 0.0;            ///< N·m/s, the worse joint
    double maxTorque = 0.0;             ///< N·m, the worse joint
    bool budgetHeld = false;            ///< every budget on both joints
};

/// A study's rows: searches in task order, each search's scenarios after it in set
/// order.
struct StudyRecords {
    std::vector<SearchRecord> searches;
    std::vector<ScenarioRecord> scenarios;
};

[[nodiscard]] std::string_view toString(SearchKind k);
[[nodiscard]] std::string_view toString(StudySet s);

/// The rows as CSV text (searches.csv and scenarios.csv), every number in its shortest
/// form that reads back to the same bits.
[[nodiscard]] std::string searchesCsv(const std::vector<SearchRecord>& rows);
[[nodiscard]] std::string scenariosCsv(const std::vector<ScenarioRecord>& rows);

/// Reads what searchesCsv / scenariosCsv wrote; nullopt and *error ("line N: why").
std::optional<std::vector<SearchRecord>> parseSearchesCsv(std::string_view text,
                                                          std::string* error);
std::optional<std::vector<ScenarioRecord>> parseScenariosCsv(std::string_view text,
                                                             std::string* error);

}  // namespace sa
