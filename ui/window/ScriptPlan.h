#pragma once
/// @file ScriptPlan.h
/// Where a scripted window stops (--run-for) and branches (--branch-at), on the
/// control grid of the runs it makes: read once the scenario is known, before the
/// window opens, so a branch that cannot be made is refused (exit 2, one line).

#include <QString>
#include <QStringList>

#include <optional>

#include "sim/Scenario.h"
#include "window/GuiOptions.h"

namespace sa::ui {

/// A scripted run's stops as whole control steps of the first run.
struct ScriptPlan {
    double dt = 0.0;       ///< the control period, s
    long runSteps = 0;     ///< --run-for's step; 0 when not asked
    long branchStep = -1;  ///< --branch-at's step; < 0 for no branch
    QStringList notes;     ///< a time off the grid and the step taken for it
    [[nodiscard]] double runFor() const { return double(runSteps) * dt; }
    [[nodiscard]] double branchAt() const { return double(branchStep) * dt; }
};

/// o's stops on the grid of `first` (the run --branch-at branches: the scenario, with
/// the first --compare law), each at the nearest step (half-way: the later one), with a
/// note for each time not on the grid. nullopt and *error ("--branch-at = 2: must lie
/// inside the run, which ends at t = 1 s (loop.duration)") when the branch falls
/// before the first step, at or after --run-for or the run's end, or `branched` (its
/// settings) ends it where it starts.
std::optional<ScriptPlan> planScript(const GuiOptions& o, const Scenario& first,
                                     const Scenario& branched, QString* error);

}  // namespace sa::ui
