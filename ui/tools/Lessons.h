#pragma once
/// @file Lessons.h
/// Help > Lessons: seven short guided experiments. Each loads a scenario as a few runs side
/// by side, sets the charts' time window, and says beside the charts what to change and
/// what to look for. A lesson runs until its time window is first full, the moment its
/// text describes, and pauses there; Run goes on. What each one promises is checked against the
/// simulation (test_ui_lessons), so the text cannot drift from what a user sees.

#include <QString>
#include <functional>
#include <vector>

#include "plot/ChartPanel.h"
#include "sim/Scenario.h"

namespace sa::ui {

struct Lesson {
    QString key;     ///< for `gui --lesson KEY`, e.g. "chattering"
    QString title;   ///< the menu's entry
    QString preset;  ///< the scenario every run starts from, ":paper-sine"
    /// One change of the preset per run, in the order the Runs panel lists them.
    std::vector<std::function<void(Scenario&)>> runs;
    double timeWindow = 10.0;  ///< the charts' time window, s; the lesson pauses there
    /// The run the text points at (an index into runs): selected once the runs are in,
    /// so that the panel edits it and the guides (S = 0, ±φ) are its own.
    std::size_t selected = 0;
    /// The chart the text points at: wanted first, so that it shows where few fit.
    ChartPanel::Chart chart = ChartPanel::Positions;
    QString text;  ///< what to look for and what to change, rich text
};

/// The seven lessons, in teaching order.
[[nodiscard]] const std::vector<Lesson>& lessons();
/// The lesson with this key; nullptr when there is none.
[[nodiscard]] const Lesson* findLesson(const QString& key);
/// The lesson's runs: its preset changed by each of its run changes.
[[nodiscard]] std::vector<Scenario> lessonScenarios(const Lesson& lesson);

}  // namespace sa::ui
