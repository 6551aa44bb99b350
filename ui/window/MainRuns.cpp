// MainWindow's runs: taking them from the batches, drawing them, and what the Runs
// panel asks for (compare with, all controllers, select, show, solo, remove).
#include <QDockWidget>
#include <QMessageBox>
#include <QPushButton>
#include <QStatusBar>
#include <algorithm>
#include <cmath>

#include "plot/ChartPanel.h"
#include "run/RunSet.h"
#include "runs/RunNames.h"
#include "runs/RunsPanel.h"
#include "runs/Timeline.h"
#include "settings/ControlPanel.h"
#include "sim/ScenarioDifference.h"
#include "tools/TunePanel.h"
#include "views/ArmView.h"
#include "views/FuzzyView.h"
#include "window/MainWindow.h"
#include "window/ScreenFit.h"

namespace sa::ui {

const RunHistory& MainWindow::history() const {
    static const RunHistory none;
    const RunView* r = runs_.selected();
    return r ? r->history : none;
}

std::string MainWindow::nameOf(const Scenario& s) const {
    return describeDifference(base_, s, Wording::Symbols);
}

void MainWindow::placeRunsDock(int height) {
    auto* runs = findChild<QDockWidget*>("runsDock");
    if (height < kCompactHeight) {
        addDockWidget(Qt::LeftDockWidgetArea, runs);
        tabifyDockWidget(findChild<QDockWidget*>("settingsDock"), runs);
        findChild<QDockWidget*>("settingsDock")->raise();
    } else {
        addDockWidget(Qt::BottomDockWidgetArea, runs);
        // A header and a few rows (it scrolls for eight).
        resizeDocks({runs}, {150}, Qt::Vertical);
    }
}

void MainWindow::connectRuns() {
    connect(runsPanel_, &RunsPanel::compareWith, this, &MainWindow::addRun);
    connect(runsPanel_, &RunsPanel::allControllers, this, &MainWindow::addAllControllers);
    connect(runsPanel_, &RunsPanel::runSelected, this, &MainWindow::selectRun);
    connect(runsPanel_, &RunsPanel::visibilityChanged, this, &MainWindow::setRunVisible);
    connect(runsPanel_, &RunsPanel::soloRequested, this, &MainWindow::soloRun);
    connect(runsPanel_, &RunsPanel::removeRequested, this, &MainWindow::removeRun);
}

void MainWindow::takeRuns(const SampleBatch& b) {
    const bool structure = runs_.take(b);
    std::vector<std::string> names;
    for (const RunView& r : runs_.runs()) names.push_back(nameOf(r.applied));
    names = distinctNames(names);
    for (std::size_t k = 0; k < names.size(); ++k) {
        const RunView& r = runs_.runs()[k];
        QString name = QString::fromStdString(names[k]);
        if (r.branchedAt >= 0.0) name += QStringLiteral(" @ %1 s").arg(r.branchedAt, 0, 'g', 4);
        runs_.rename(r.id, name);
    }
    if (const RunView* r = runs_.selected(); r && r->id != editing_) {
        // The run edited is gone (or this is the first batch): the panel shows the one
        // that is selected now.
        const bool first = editing_ == 0;
        editing_ = r->id;
        if (!first) {
            controls_->setScenario(r->applied);
            arm_->clearTrace();
        }
        runsPanel_->showSelected(editing_);
    }
    if (structure) {
        runsPanel_->refresh(true);
        runsPanel_->setRoom(runs_.size() < RunSet::kMaxRuns);
    }
    // A branch made here is the run to change next: it is selected once it comes in.
    if (selectAbove_ >= 0)
        for (const RunView& r : runs_.runs())
            if (r.id > selectAbove_) {
                selectAbove_ = -1;
                selectRun(r.id);
                break;
            }
    if (const RunView* r = runs_.find(editing_))
        controls_->setEditedRun(editing_, r->name, runs_.size() > 1 ? r->colour : QColor());
    for (int id : runs_.newlySnapshotCapped())
        if (const RunView* r = runs_.find(id))
            statusBar()->showMessage(
                tr("The snapshots of %1 reached their cap: a branch after its last change of "
                   "settings is no longer exact")
                    .arg(r->name),
                15000);
    for (int id : runs_.newlyCapped())
        if (const RunView* r = runs_.find(id))
            statusBar()->showMessage(
                tr("The history of %1 reached its cap of %2 samples: the oldest are being "
                   "dropped, so an export no longer starts at t = 0 (`slidingarm run` records "
                   "runs of any length).")
                    .arg(r->name)
                    .arg(r->history.cap()),
                15000);
}

void MainWindow::showRuns() {
    const bool scrubbing = std::isfinite(cursor_);
    // Live, the window ends at the latest time; at a cursor, it holds the cursor.
    double t1 = std::max(simTime_, windowSeconds_);
    if (scrubbing)
        t1 = std::clamp(cursor_ + 0.5 * windowSeconds_, windowSeconds_,
                        std::max(simTime_, windowSeconds_));
    const double t0 = t1 - windowSeconds_;
    std::vector<RunCurves> curves;
    std::vector<ArmView::Ghost> ghosts;
    const RunView* sel = runs_.selected();
    Sample pose = current_;
    atCursor_.clear();
    for (const RunView& r : runs_.runs()) {
        if (!r.visible && runs_.size() > 1 && &r != sel) continue;
        if (r.visible || runs_.size() == 1)
            curves.push_back({r.history.since(t0), r.colour, r.name, r.history.samples(),
                              r.history.generation(), r.id});
        Sample s = r.current;
        if (scrubbing) {
            // A run that started (branched) after the cursor has no pose there.
            const Sample* at = sampleAt(r.history, cursor_);
            if (!at || at->t > cursor_) continue;
            s = *at;
            atCursor_.emplace_back(r.id, s);
        }
        if (&r == sel)
            pose = s;
        else
            ghosts.push_back({s, r.colour});
    }
    // The selected run drawn last, over the others: its curves are never hidden.
    if (sel)
        std::stable_partition(curves.begin(), curves.end(),
                              [&](const RunCurves& c) { return c.id != sel->id; });
    charts_->showRuns(curves, t0, t1);
    showChangeMarks(t0, t1);
    // The selected run's arm, opaque in its colour once there are several.
    arm_->setGhosts(std::move(ghosts), runs_.size() > 1 && sel ? sel->colour : QColor());
    if (scrubbing) arm_->clearTrace();
    arm_->setSample(pose);
    if (const RunHistory& h = history(); !h.empty())
        timeline_->setSpan(h.samples().front().t, h.samples().back().t, sel->dt);
    if (scrubbing) showCursorValues();
    if (!tableClock_.isValid() || tableClock_.elapsed() >= kReadoutMs || !worker().running()) {
        tableClock_.start();
        runsPanel_->refresh(false);
    }
}

// The moments the drawn runs' settings changed within [t0, t1]: in the run's colour with
// its name once there are several, in a quiet grey beside one run's joint colours.
void MainWindow::showChangeMarks(double t0, double t1) {
    std::vector<PlotMark> marks;
    const bool several = runs_.size() > 1;
    for (const RunView& r : runs_.runs()) {
        if (several && !r.visible) continue;
        for (const ChangeMark& m : r.changes.marks()) {
            if (m.t < t0 || m.t > t1) continue;
            QString text = tr("t = %1 s: %2").arg(m.t, 0, 'f', 3).arg(m.what);
            if (several) text = r.name + QStringLiteral(" — ") + text;
            marks.push_back({m.t, several ? r.colour : QColor(0x55, 0x55, 0x55), text});
        }
    }
    charts_->setMarks(marks);
}

void MainWindow::addRun(ControllerKind kind) {
    if (!sim_) return;
    if (runs_.size() >= RunSet::kMaxRuns) {
        statusBar()->showMessage(tr("At most %1 runs side by side").arg(RunSet::kMaxRuns), 6000);
        return;
    }
    Scenario s = controls_->scenario();
    s.control.controller.kind = kind;
    worker().addRun(s, nameOf(s));
}

void MainWindow::compare(const std::vector<ControllerKind>& kinds) {
    if (!sim_ || kinds.empty()) return;
    std::vector<std::pair<Scenario, std::string>> list;
    for (ControllerKind k : kinds) {
        if (list.size() >= RunSet::kMaxRuns) break;
        Scenario s = controls_->scenario();
        s.control.controller.kind = k;
        list.emplace_back(s, nameOf(s));
    }
    worker().replaceRuns(list);
}

// One run per law from t = 0 takes the place of every run: asked first when that loses
// something (several runs, a branch, a history): Replace, Add beside (the laws not run yet,
// as many as there is room for) or Cancel, Cancel the default.
void MainWindow::addAllControllers() {
    const auto all = allControllers();
    const std::vector<ControllerKind> kinds(all.begin(), all.end());
    const auto& runs = runs_.runs();
    const bool branched =
        std::any_of(runs.begin(), runs.end(), [](const RunView& r) { return r.branchedAt >= 0.0; });
    const bool started =
        std::any_of(runs.begin(), runs.end(), [](const RunView& r) { return r.time > 0.0; });
    if (runs.size() <= 1 && !branched && !started) return compare(kinds);
    if (auto* open = findChild<QMessageBox*>("replaceRuns"); open && open->isVisible()) {
        open->raise();
        return;
    }
    std::vector<ControllerKind> missing;
    for (ControllerKind k : kinds)
        if (std::none_of(runs.begin(), runs.end(),
                         [k](const RunView& r) { return r.applied.control.controller.kind == k; }))
            missing.push_back(k);
    const std::size_t room = RunSet::kMaxRuns - std::min(RunSet::kMaxRuns, runs.size());
    const std::size_t beside = std::min(room, missing.size());
    const QString what = runs.size() == 1 ? tr("the run and its history")
                                          : tr("the %1 runs and their histories").arg(runs.size());
    auto* ask = new QMessageBox(QMessageBox::Question, tr("All controllers"),
                                tr("Replace %1%2 with one run of each of the %3 laws from t = 0?")
                                    .arg(what, branched ? tr(", the branches included") : QString())
                                    .arg(kinds.size()),
                                QMessageBox::Ok | QMessageBox::Cancel, this);
    ask->setObjectName("replaceRuns");
    ask->setAttribute(Qt::WA_DeleteOnClose);
    ask->button(QMessageBox::Ok)->setText(tr("Replace"));
    QPushButton* add = ask->addButton(tr("Add beside"), QMessageBox::AcceptRole);
    add->setObjectName("addBeside");
    // The panel offers All controllers only while there is room, so at least one law fits.
    ask->setInformativeText(
        beside == missing.size()
            ? tr("Add beside keeps these runs and adds the %1 laws not run yet; each catches up "
                 "from t = 0.")
                  .arg(beside)
            : tr("Add beside keeps these runs and adds %1 of the %2 laws not run yet (at most %3 "
                 "runs side by side); each catches up from t = 0.")
                  .arg(beside)
                  .arg(missing.size())
                  .arg(RunSet::kMaxRuns));
    ask->setDefaultButton(QMessageBox::Cancel);
    ask->setEscapeButton(QMessageBox::Cancel);
    missing.resize(beside);
    connect(ask, &QMessageBox::finished, this, [this, ask, add, kinds, missing] {
        if (ask->clickedButton() == ask->button(QMessageBox::Ok)) compare(kinds);
        if (ask->clickedButton() == add)
            for (ControllerKind k : missing) addRun(k);
    });
    ask->open();
}

void MainWindow::removeRun(int id) {
    if (!sim_) return;
    if (runs_.size() <= 1) {
        statusBar()->showMessage(tr("The last run stays: load a scenario to start another"), 6000);
        return;
    }
    worker().removeRun(id);
}

void MainWindow::selectRun(int id) {
    const RunView* r = runs_.find(id);
    if (!r) return;
    runs_.select(id);
    editing_ = id;
    controls_->setEditedRun(id, r->name, runs_.size() > 1 ? r->colour : QColor());
    controls_->setScenario(r->applied);
    arm_->setArm(r->applied.arm);
    fuzzy_->setModel(r->applied.arm, r->applied.fuzzy);
    arm_->clearTrace();
    current_ = r->current;
    metrics_ = r->metrics;
    applied_ = r->applied;
    runsPanel_->showSelected(id);
    if (tuner_) tuner_->setRun(r->applied, r->name);
    markDirty();
}

void MainWindow::setRunVisible(int id, bool shown) {
    runs_.setVisible(id, shown);
    runsPanel_->refresh(false);
    markDirty();
}

void MainWindow::soloRun(int id) {
    runs_.solo(id);
    runsPanel_->refresh(false);
    markDirty();
}

}  // namespace sa::ui
