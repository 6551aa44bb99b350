#include "window/MainWindow.h"

#include <QCloseEvent>
#include <QDockWidget>
#include <QLabel>
#include <QResizeEvent>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QSplitter>
#include <QStatusBar>
#include <algorithm>
#include <cstdio>

#include "control/ControllerRegistry.h"
#include "io/ScenarioIo.h"
#include "plot/ChartPanel.h"
#include "plot/Palette.h"
#include "runs/RecentRms.h"
#include "runs/RunsPanel.h"
#include "settings/ControlPanel.h"
#include "views/ArmView.h"
#include "views/FuzzyView.h"
#include "window/Presentation.h"
#include "window/SavedSettings.h"
#include "window/ScreenFit.h"
#include "window/StatusLine.h"
#include "window/WindowMenus.h"

namespace sa::ui {

MainWindow::MainWindow(bool useSavedSettings, QWidget* parent)
    : QMainWindow(parent), useSaved_(useSavedSettings) {
    setWindowTitle(tr("slidingarm — type-2 fuzzy NFTSMC of a two-link arm"));
    QString notice;
    const Scenario start = useSaved_ ? readSavedScenario(&notice) : Scenario{};
    base_ = start;
    sim_ = std::make_unique<SimulationThread>(start, nameOf(start));
    applied_ = start;
    connect(sim_->worker(), &SimulationWorker::batchReady, this, &MainWindow::take);
    connect(sim_->worker(), &SimulationWorker::diverged, this, [this](const QString& m) {
        // One run of several stops; the window pauses when the worker has nothing left.
        const bool all = !worker().running();
        alertLabel_->setText(all ? tr("Diverged: %1 — paused; Reset to start again").arg(m)
                                 : tr("Diverged: %1 — that run stopped").arg(m));
        alertLabel_->show();
        if (all) setRunning(false);
    });
    connect(sim_->worker(), &SimulationWorker::settingsRefused, this, [this](const QString& m) {
        statusBar()->showMessage(tr("Settings refused by the loop: %1").arg(m), 8000);
    });
    buildPanels();
    actions_ = addMenus(*this);
    controls_->setScenario(start);
    arm_->setArm(start.arm);
    fuzzy_->setModel(start.arm, start.fuzzy);
    connect(controls_, &ControlPanel::scenarioChanged, this, &MainWindow::showModel);
    sim_->start();  // connected: its first batch, the state at t = 0, reaches take()
    wall_.start();
    // One frame at most kFrameMs after the first change, however many follow it.
    frameTimer_.setSingleShot(true);
    frameTimer_.setInterval(kFrameMs);
    connect(&frameTimer_, &QTimer::timeout, this, &MainWindow::refreshFrame);
    markDirty();
    fitScreen();
    if (useSaved_) restore();
    if (!notice.isEmpty()) {
        std::fprintf(stderr, "slidingarm gui: %s\n", qPrintable(notice));
        statusBar()->showMessage(notice, 30000);
    }
}

// The thread ends (quit + wait) before the panels that its queued batches would reach.
// Hidden while its members live: QWidget's destructor hides a shown window's children only
// after them, and the Runs table would then ask the runs, gone, for its column widths.
MainWindow::~MainWindow() {
    sim_.reset();
    hide();
}

// Opens inside the screen's available area, in its logical pixels (so a scale factor
// shrinks what fits); on a narrow screen the fuzzy model's dock is a tab of the settings.
void MainWindow::fitScreen() {
    auto* settings = findChild<QDockWidget*>("settingsDock");
    auto* fuzzy = findChild<QDockWidget*>("fuzzyDock");
    const QRect available = screen()->availableGeometry();
    if (available.width() < kCompactWidth) {
        tabifyDockWidget(settings, fuzzy);
        settings->raise();
    }
    placeRunsDock(available.height());
    setGeometry(openingGeometry(available, {1600, 960}, minimumSizeHint()));
    if (available.width() >= kCompactWidth)
        resizeDocks({settings, fuzzy}, {400, 330}, Qt::Horizontal);
    if (available.height() >= kCompactHeight) placeRunsDock(available.height());  // its height
}

// A window its layout made grow to a larger minimum (the timeline's values shown, larger
// text) stays on its screen; a size asked for (--size, the user's) is left as it is.
void MainWindow::resizeEvent(QResizeEvent* e) {
    QMainWindow::resizeEvent(e);
    const QSize was = e->oldSize(), now = e->size();
    const bool grownToMinimum =
        was.isValid() && ((now.height() > was.height() && now.height() == minimumHeight()) ||
                          (now.width() > was.width() && now.width() == minimumWidth()));
    if (grownToMinimum && std::isfinite(cursor_)) grewForCursor_ = true;
    if (grownToMinimum && screen() && !screen()->availableGeometry().contains(frameGeometry()))
        QMetaObject::invokeMethod(this, &MainWindow::keepOnScreen, Qt::QueuedConnection);
}

void MainWindow::keepOnScreen() {
    if (isFullScreen() || isMaximized() || !screen()) return;
    const QRect avail = screen()->availableGeometry();
    const QMargins frame(geometry().left() - frameGeometry().left(),
                         geometry().top() - frameGeometry().top(),
                         frameGeometry().right() - geometry().right(),
                         frameGeometry().bottom() - geometry().bottom());
    const QSize room = avail.size().shrunkBy(frame);
    if (width() > room.width() || height() > room.height()) resize(size().boundedTo(room));
    QRect f = frameGeometry();
    f.moveRight(std::min(f.right(), avail.right()));
    f.moveBottom(std::min(f.bottom(), avail.bottom()));
    f.moveLeft(std::max(f.left(), avail.left()));
    f.moveTop(std::max(f.top(), avail.top()));
    if (f.topLeft() != frameGeometry().topLeft()) move(f.topLeft());
}

void MainWindow::buildPanels() {
    charts_ = new ChartPanel;
    arm_ = new ArmView;
    auto* split = new QSplitter(Qt::Horizontal);
    split->addWidget(arm_);
    split->addWidget(chartColumn());  // the charts over the timeline (MainRuns.cpp)
    split->setStretchFactor(0, 2);
    split->setStretchFactor(1, 5);
    setCentralWidget(split);

    controls_ = new ControlPanel(sim_->worker());
    auto* scroll = new QScrollArea;
    scroll->setWidget(controls_);
    scroll->setWidgetResizable(true);
    scroll->setMinimumWidth(kSettingsWidth);
    auto* controlDock = new QDockWidget(tr("Settings"), this);
    controlDock->setObjectName("settingsDock");
    controlDock->setWidget(scroll);
    addDockWidget(Qt::LeftDockWidgetArea, controlDock);

    fuzzy_ = new FuzzyView;
    auto* fuzzyDock = new QDockWidget(tr("Type-2 fuzzy model"), this);
    fuzzyDock->setObjectName("fuzzyDock");
    runsPanel_ = new RunsPanel(runs_);
    auto* runsDock = new QDockWidget(tr("Runs"), this);
    runsDock->setObjectName("runsDock");
    runsDock->setWidget(runsPanel_);
    addDockWidget(Qt::BottomDockWidgetArea, runsDock);
    connectRuns();
    fuzzyDock->setWidget(fuzzy_);
    addDockWidget(Qt::RightDockWidgetArea, fuzzyDock);
    // The fuzzy model's view shows while the selected law runs on that model.
    connect(controls_, &ControlPanel::fuzzyModelUsed, fuzzyDock, &QDockWidget::setVisible);

    // Messages on the left, in their own room; the readouts on the right (StatusLine).
    auto* line = new StatusLine(*statusBar());
    alertLabel_ = new QLabel;
    alertLabel_->setStyleSheet(colour::textIn(colour::kAlert) + " font-weight: bold;");
    alertLabel_->hide();
    line->addLeft(alertLabel_);
    timeLabel_ = new QLabel;
    timeLabel_->setObjectName("statusTime");
    rtfLabel_ = new QLabel;
    rtfLabel_->setObjectName("statusPace");
    rtfLabel_->setToolTip(tr("The measured real-time factor: sim time per wall time"));
    rmsLabel_ = new QLabel;
    rmsLabel_->setObjectName("statusRms");
    rmsLabel_->setToolTip(
        tr("The RMS error of each joint since the last reset, then over the "
           "charts' time window"));
    for (QLabel* l : {timeLabel_, rtfLabel_, rmsLabel_}) line->addReadout(l);
}

quint64 MainWindow::lastPosted() const {
    return std::max(posted_, controls_->lastPosted());
}

void MainWindow::showModel(const Scenario& s) {
    arm_->setArm(s.arm);
    fuzzy_->setModel(s.arm, s.fuzzy);
}

// A scenario loaded starts again with one run of it.
void MainWindow::useScenario(const Scenario& s) {
    base_ = s;
    controls_->setScenario(s);
    if (sim_) {
        worker().replaceRuns({{s, nameOf(s)}});
        // Also posted to the new run (the first), so that a batch of this generation or a
        // later one is known to run s.
        posted_ = worker().submit(s);
    }
    arm_->setArm(s.arm);
    fuzzy_->setModel(s.arm, s.fuzzy);
    reset();
}

bool MainWindow::loadScenario(const QString& spec, QString* error) {
    try {
        useScenario(io::loadScenario(spec).scenario);
        return true;
    } catch (const io::ScenarioError& e) {
        if (error) *error = QString::fromUtf8(e.what());
        return false;
    }
}

void MainWindow::setRunning(bool on) {
    if (!sim_) return;
    if (on) clearCursor();
    // A lesson's "paused" is no longer true once it runs on.
    if (on && statusBar()->currentMessage() == lessonPausedSaid_) statusBar()->clearMessage();
    worker().setRunning(on);
    actions_->showRunning(on);
    pace_.clear();  // measured again from the next batch, not across the pause
    markDirty();
}

void MainWindow::step() {
    if (!sim_) return;
    setRunning(false);
    worker().requestStep();
}

void MainWindow::reset() {
    if (!sim_) return;
    alertLabel_->hide();
    worker().requestReset();
    controls_->resetApplied();
}

void MainWindow::setSpeed(double factor) {
    if (sim_) worker().setSpeed(factor);
    speed_ = factor;
    actions_->showSpeed(factor);
}

void MainWindow::setTimeWindow(double seconds) {
    windowSeconds_ = std::clamp(seconds, kMinWindowSeconds, kMaxWindowSeconds);
    actions_->showTimeWindow(windowSeconds_);
    markDirty();
}

void MainWindow::setStopTime(double t) {
    lessonPause_ = -1.0;  // a stop of the caller's replaces the lesson's
    if (sim_) worker().setStopTime(t);
}

void MainWindow::take(const SampleBatch& b) {
    if (!sim_) return;  // a batch still queued when the window closed
    if (b.reset) {
        arm_->clearTrace();
        pace_.clear();
    }
    takeRuns(b);
    takeLesson(b);
    simTime_ = b.time;
    if (const RunView* r = runs_.selected()) {
        current_ = r->current;
        metrics_ = r->metrics;
        applied_ = r->applied;
    }
    appliedGen_ = b.generation;
    // The law that ran this batch decides whether its own state has a chart.
    const std::string_view state = controllerEntry(applied_.control.controller.kind).stateName;
    charts_->setStateName(QString::fromUtf8(state.data(), qsizetype(state.size())));
    charts_->setLaw(applied_.control);
    if (b.status != status_) actions_->showRunnable(b.status == RunStatus::Running);
    status_ = b.status;
    if (worker().running())
        pace_.take(wall_.nsecsElapsed() * 1e-9, b.time);
    else
        pace_.clear();  // a step, or the last batch before the pause
    markDirty();
    if (!worker().running() && actions_->showsRunning()) setRunning(false);  // stopped by itself
    emit batchTaken(b.time, b.generation);
}

bool MainWindow::refreshFrame() {
    if (!dirty_) return false;
    dirty_ = false;
    // The charts and the arms of every shown run (MainRuns.cpp).
    showRuns();
    fuzzy_->setInputs(current_.q[0], current_.q[1]);
    // Figures a reader reads, at ≤ 5 Hz while running (as the Runs table): each change of
    // a label's width lays the status bar out again, and the recent RMS reads the window.
    if (!statusClock_.isValid() || statusClock_.elapsed() >= kReadoutMs || !worker().running()) {
        statusClock_.start();
        updateStatus();
    }
    return true;
}

void MainWindow::markDirty() {
    dirty_ = true;
    if (autoRefresh_ && !frameTimer_.isActive()) frameTimer_.start();
}

void MainWindow::setAutoRefresh(bool on) {
    autoRefresh_ = on;
    if (on && dirty_)
        frameTimer_.start();
    else if (!on)
        frameTimer_.stop();
}

void MainWindow::updateStatus() {
    timeLabel_->setText(status_ == RunStatus::Finished
                            ? tr("t = %1 s, the end").arg(simTime_, 0, 'f', 3)
                            : tr("t = %1 s").arg(simTime_, 0, 'f', 3));
    rtfLabel_->setText(pace_.text(worker().running()));
    // Short, so that a message beside it has room: the tooltip says what the figures are.
    QString rms = tr("RMS e₁ %1, e₂ %2 rad")
                      .arg(metrics_[0].rmsError, 0, 'e', 2)
                      .arg(metrics_[1].rmsError, 0, 'e', 2);
    // Over the charts' time window too, where a gain change shows within seconds.
    if (const auto recent = recentRms(history().samples(), windowSeconds_))
        rms += tr("; last %1 s %2, %3")
                   .arg(windowSeconds_)
                   .arg((*recent)[0], 0, 'e', 2)
                   .arg((*recent)[1], 0, 'e', 2);
    rmsLabel_->setText(rms);
}

void MainWindow::onBatchTaken(QObject* receiver, std::function<void(double)> take) {
    connect(this, &MainWindow::batchTaken, receiver,
            [take = std::move(take)](double t, quint64) { take(t); });
}

Presentation& MainWindow::presentation() const {
    return actions_->presentation();
}

void MainWindow::closeEvent(QCloseEvent* e) {
    presentation().setPresenting(false);  // the geometry saved is the window's, not full screen
    if (useSaved_) persist();
    setAutoRefresh(false);
    sim_.reset();  // stop the worker before the window goes
    e->accept();
}

void MainWindow::restore() {
    QSettings s;
    restoreGeometry(s.value("window/geometry").toByteArray());
    restoreState(s.value("window/state").toByteArray());
    setTimeWindow(s.value("view/windowSeconds", kDefaultWindowSeconds).toDouble());
    bool ok = false;
    const double speed = s.value("view/speed").toDouble(&ok);
    if (ok && WindowMenus::offersSpeed(speed)) setSpeed(speed);
    presentation().setTextScale(s.value("view/textScale", 1.0).toDouble());
}

void MainWindow::persist() {
    QSettings s;
    s.setValue("window/geometry", saveGeometry());
    s.setValue("window/state", saveState());
    s.setValue("scenario/last", io::scenarioToJson(controls_->scenario()));
    s.setValue("view/windowSeconds", windowSeconds_);
    s.setValue("view/speed", speed_);
    s.setValue("view/textScale", presentation().textScale());
}

}  // namespace sa::ui
