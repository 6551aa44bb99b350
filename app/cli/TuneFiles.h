#pragma once
/// @file TuneFiles.h
/// What `slidingarm tune` writes: every evaluation (tuning.csv), the convergence
/// (convergence.csv, convergence.svg) and the fair table (fair-table.md, .csv).

#include <QByteArray>
#include <QString>

#include <optional>
#include <string>
#include <vector>

#include "tune/ScenarioSet.h"
#include "tune/Tuner.h"

namespace sa::cli {

/// One law's tuning and the figures beside it.
struct TunedLaw {
    TuneResult result;
    /// The scenario's own gains; none when a signal cut their runs short.
    std::optional<SetFigures> handTraining, handValidation;
    std::optional<SetFigures> tunedValidation;  ///< none when interrupted first
    Scenario tuned;                             ///< the base scenario with the best gains
};

/// What every law was tuned for, for the tables' headers.
struct TuneRun {
    QString spec;
    std::vector<ControllerKind> controllers;  ///< every law listed, tuned or not
    Scenario base;
    TuneSettings settings;
    std::string budgetText, trainText, validateText;
    std::vector<SetPoint> training, validation;
    int interruptedBy = 0;  ///< the signal that cut the tune short: a partial result
};

[[nodiscard]] QByteArray tuningCsv(const std::vector<TunedLaw>& laws, const TuneRun& run);
[[nodiscard]] QByteArray convergenceCsv(const std::vector<TunedLaw>& laws, const TuneRun& run);
[[nodiscard]] QByteArray fairTableCsv(const std::vector<TunedLaw>& laws, const TuneRun& run);
[[nodiscard]] QByteArray fairTableMarkdown(const std::vector<TunedLaw>& laws, const TuneRun& run);
/// Best objective so far against evaluations, one line per law, log scale.
[[nodiscard]] QByteArray convergenceSvg(const std::vector<TunedLaw>& laws, const TuneRun& run);

/// The best feasible objective after each evaluation (NaN before the first feasible
/// point), the series convergence.csv and .svg show.
[[nodiscard]] std::vector<double> bestSoFar(const TuneResult& r, const TuneSettings& settings);

/// "k01 = 5, k02 = 0.5, ...": the searched gains of the law as s has them, to four
/// significant digits, or exactly (reading back to the same double) when `exact`.
[[nodiscard]] std::string gainsText(const TunedLaw& l, const Scenario& s, bool exact = true);
/// True when f ran everywhere and meets every budget.
[[nodiscard]] bool meetsBudgets(const SetFigures& f, const TuneSettings& settings);

}  // namespace sa::cli
