// MainWindow's lessons: setting the window up for one, and the dock that explains it.
#include <QDockWidget>
#include <QScreen>
#include <QStatusBar>
#include <algorithm>

#include "io/ScenarioIo.h"
#include "plot/ChartPanel.h"
#include "settings/ControlPanel.h"
#include "tools/LessonPanel.h"
#include "tools/Lessons.h"
#include "views/ArmView.h"
#include "views/FuzzyView.h"
#include "window/MainWindow.h"
#include "window/ScreenFit.h"

namespace sa::ui {

void MainWindow::openLesson(int index) {
    const auto& all = lessons();
    if (!sim_ || index < 0 || index >= int(all.size())) return;
    const Lesson& lesson = all[std::size_t(index)];
    const std::vector<Scenario> runs = lessonScenarios(lesson);
    if (!lessonDock_) {
        lessonPanel_ = new LessonPanel;
        connect(lessonPanel_, &LessonPanel::openRequested, this, &MainWindow::openLesson);
        lessonDock_ = new QDockWidget(tr("Lesson"), this);
        lessonDock_->setObjectName("lessonDock");
        lessonDock_->setWidget(lessonPanel_);
        // Beside the charts where the screen has room; on a narrow one a tab over the
        // settings, so the window still fits.
        if (screen()->availableGeometry().width() >= kCompactWidth) {
            addDockWidget(Qt::RightDockWidgetArea, lessonDock_);
        } else {
            addDockWidget(Qt::LeftDockWidgetArea, lessonDock_);
            tabifyDockWidget(findChild<QDockWidget*>("settingsDock"), lessonDock_);
        }
    }
    setRunning(false);
    clearCursor();
    // The runs' names say how each differs from the lesson's preset.
    base_ = io::loadScenario(lesson.preset).scenario;
    const Scenario& selected = runs.at(lesson.selected);
    controls_->setScenario(selected);
    std::vector<std::pair<Scenario, std::string>> list;
    for (const Scenario& s : runs) list.emplace_back(s, nameOf(s));
    int lastId = 0;
    for (const RunView& r : runs_.runs()) lastId = std::max(lastId, r.id);
    lessonSelect_ = LessonSelect{lastId, runs.size(), lesson.selected};
    worker().replaceRuns(list);
    arm_->setArm(selected.arm);
    fuzzy_->setModel(selected.arm, selected.fuzzy);
    reset();
    setTimeWindow(lesson.timeWindow);
    charts_->setWanted(lesson.chart, true);
    setSpeed(1.0);
    // It pauses when its window is first full: the moment its text describes.
    worker().setStopTime(lesson.timeWindow);
    lessonPause_ = lesson.timeWindow;
    lessonPanel_->show(index);
    lessonDock_->show();
    lessonDock_->raise();
    setRunning(true);
}

void MainWindow::takeLesson(const SampleBatch& b) {
    // The run the lesson's text points at, once the batch lists the lesson's runs.
    if (lessonSelect_ && runs_.size() == lessonSelect_->runs &&
        runs_.runs().front().id > lessonSelect_->idsAbove) {
        const std::size_t k = lessonSelect_->select;
        lessonSelect_.reset();
        selectRun(runs_.runs()[k].id);
    }
    if (lessonPause_ >= 0.0 && !worker().running() &&
        SimulationWorker::reachedStop(b.time, lessonPause_, b.dt)) {
        worker().setStopTime(-1.0);  // Run goes on from here
        lessonPause_ = -1.0;
        lessonPausedSaid_ =
            tr("Lesson paused at t = %1 s: Run (Space) goes on").arg(b.time, 0, 'g', 4);
        statusBar()->showMessage(lessonPausedSaid_, 15000);
    }
}

}  // namespace sa::ui
