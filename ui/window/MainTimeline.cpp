// MainWindow's timeline: the cursor over the recorded history, the values there, and
// Branch here.
#include <QEvent>
#include <QStatusBar>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "plot/ChartPanel.h"
#include "run/RunSet.h"
#include "runs/Timeline.h"
#include "window/MainWindow.h"

namespace sa::ui {

namespace {

QString pair(const std::array<double, 2>& v) {
    return QStringLiteral("(%1, %2)").arg(v[0], 0, 'f', 4).arg(v[1], 0, 'f', 4);
}

}  // namespace

QWidget* MainWindow::chartColumn() {
    timeline_ = new Timeline;
    auto* column = new QWidget;
    auto* layout = new QVBoxLayout(column);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    layout->addWidget(charts_, 1);
    layout->addWidget(timeline_);
    connect(timeline_, &Timeline::scrubbed, this, &MainWindow::setCursorTime);
    connect(timeline_, &Timeline::liveRequested, this, &MainWindow::clearCursor);
    connect(timeline_, &Timeline::branchRequested, this, [this] { branchHere(); });
    return column;
}

void MainWindow::setCursorTime(double t) {
    if (!std::isfinite(t)) return clearCursor();
    setRunning(false);
    const RunHistory& h = history();
    // Up to the run's time: the latest state, one period after the latest sample.
    if (const RunView* r = runs_.selected(); r && !h.empty())
        t = std::clamp(t, h.samples().front().t, r->time);
    if (!std::isfinite(cursor_)) {
        beforeCursor_ = size();  // the readout's lines may make it grow: Live takes it back
        grewForCursor_ = shrinkPending_ = false;
    }
    cursor_ = t;
    charts_->setCursor(t);
    timeline_->showCursor(t);
    markDirty();
}

void MainWindow::clearCursor() {
    if (!std::isfinite(cursor_)) return;
    cursor_ = std::numeric_limits<double>::quiet_NaN();
    charts_->setCursor(cursor_);
    timeline_->showCursor(cursor_);
    atCursor_.clear();
    markDirty();
    // The window grew to hold the readout's lines: back to its size before them once the
    // layout has let them go (its least size falls then; see event()).
    shrinkPending_ = grewForCursor_;
    grewForCursor_ = false;
    leastWithLines_ = minimumSize();
}

bool MainWindow::event(QEvent* e) {
    const bool handled = QMainWindow::event(e);
    if (e->type() == QEvent::LayoutRequest && shrinkPending_ && minimumSize() != leastWithLines_) {
        shrinkPending_ = false;
        if (!std::isfinite(cursor_) && !isFullScreen() && !isMaximized())
            resize(beforeCursor_.expandedTo(minimumSize()));
    }
    return handled;
}

// q, e, Γ and S of every shown run at the cursor, a line each in the run's colour.
void MainWindow::showCursorValues() {
    std::vector<CursorLine> lines;
    for (const auto& [id, s] : atCursor_) {
        const RunView* r = runs_.find(id);
        if (!r) continue;
        lines.push_back({r->colour, r->name,
                         QStringLiteral("q = %1 rad, e = %2 rad, Γ = %3 N·m, S = %4")
                             .arg(pair(s.q), pair(s.e), pair(s.tau), pair(s.s))});
    }
    timeline_->setValues(std::move(lines));
}

bool MainWindow::branchHere(const Scenario* changed) {
    const RunView* r = runs_.selected();
    if (!sim_ || !r || !std::isfinite(cursor_) || r->history.empty()) {
        statusBar()->showMessage(tr("Drag the timeline to the time to branch from"), 6000);
        return false;
    }
    if (runs_.size() >= RunSet::kMaxRuns) {
        statusBar()->showMessage(tr("At most %1 runs side by side").arg(RunSet::kMaxRuns), 6000);
        return false;
    }
    // The state at time t is the one after t / dt steps (the sample at t is what the step
    // from there records); at the live end, the latest state.
    const long first = std::lround(r->history.samples().front().t / r->dt);
    const long step = std::clamp(std::lround(cursor_ / r->dt), first, r->steps);
    const Scenario s = changed ? *changed : r->applied;
    for (const RunView& v : runs_.runs()) selectAbove_ = std::max(selectAbove_, v.id);
    worker().branchRun(r->id, step, s, nameOf(s));
    statusBar()->showMessage(
        tr("Branched %1 at t = %2 s: the branch is selected; change its settings, then Run")
            .arg(r->name)
            .arg(step * r->dt),
        8000);
    return true;
}

}  // namespace sa::ui
