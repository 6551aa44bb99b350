#include "window/ScriptPlan.h"

#include <algorithm>
#include <cmath>

#include "io/OptionText.h"
#include "params/Number.h"

namespace sa::ui {

namespace {

QString seconds(double t) {
    return QString::fromStdString(number(t));
}

// t's nearest step at `rate` (half-way: the later), and a note when t is not on the grid.
long nearestStep(const char* option, double t, double rate, const char* what, QStringList& notes) {
    const double periods = t * rate;
    const long step = std::lround(periods);
    // As `run` rounds loop.duration: the product's own rounding stays far below this.
    if (std::abs(periods - double(step)) > 1e-6)
        notes << QStringLiteral(
                     "%1 = %2 s is not on the control grid (%3 Hz); %4 the nearest "
                     "step, t = %5 s")
                     .arg(option, seconds(t), seconds(rate), what, seconds(double(step) / rate));
    return step;
}

}  // namespace

std::optional<ScriptPlan> planScript(const GuiOptions& o, const Scenario& first,
                                     const Scenario& branched, QString* error) {
    ScriptPlan plan;
    const double rate = first.loop.rate;
    plan.dt = 1.0 / rate;
    if (o.runFor > 0.0)  // at least one step: the worker pauses after a step, never before
        plan.runSteps =
            std::max(1L, nearestStep("--run-for", o.runFor, rate, "runs to", plan.notes));
    if (o.branchAt < 0.0) return plan;
    const QString at = QString::fromStdString(number(o.branchAt));
    auto refuse = [&](const QString& why) {
        *error = io::optionError("--branch-at", at, why);
        return std::nullopt;
    };
    QStringList notes;
    plan.branchStep = nearestStep("--branch-at", o.branchAt, rate, "branches at", notes);
    const QString nearest = QStringLiteral("at %1 Hz the nearest step to it is t = %2 s")
                                .arg(seconds(rate), seconds(plan.branchAt()));
    if (plan.branchStep < 1)
        return refuse(QStringLiteral("must come at least one control step (%1 s at %2 Hz) into "
                                     "the run")
                          .arg(seconds(plan.dt), seconds(rate)));
    if (plan.branchStep >= first.loop.stepCount())
        return refuse(QStringLiteral("must lie inside the run, which ends at t = %1 s "
                                     "(loop.duration)")
                          .arg(seconds(double(first.loop.stepCount()) * plan.dt)));
    if (plan.branchStep >= plan.runSteps)
        return refuse(QStringLiteral("must come before --run-for, which ends at t = %1 s; %2")
                          .arg(seconds(plan.runFor()), nearest));
    if (branched.loop.stepCount() <= plan.branchStep) {
        *error = io::optionError(
            "--set", QStringLiteral("loop.duration=") + seconds(branched.loop.duration),
            QStringLiteral("loop.duration must exceed --branch-at = %1 s, where the branch "
                           "starts; at %2 Hz both come to step %3")
                .arg(at, seconds(rate))
                .arg(plan.branchStep));
        return std::nullopt;
    }
    plan.notes << notes;
    return plan;
}

}  // namespace sa::ui
