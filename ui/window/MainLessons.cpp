// MainWindow's lessons: setting the window up for one, and the dock that explains it.
#include <QDockWidget>
#include <QScreen>

#include "io/ScenarioIo.h"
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
    controls_->setScenario(runs.front());
    std::vector<std::pair<Scenario, std::string>> list;
    for (const Scenario& s : runs) list.emplace_back(s, nameOf(s));
    worker().replaceRuns(list);
    arm_->setArm(runs.front().arm);
    fuzzy_->setModel(runs.front().arm, runs.front().fuzzy);
    reset();
    setTimeWindow(lesson.timeWindow);
    setSpeed(1.0);
    lessonPanel_->show(index);
    lessonDock_->show();
    lessonDock_->raise();
    setRunning(true);
}

}  // namespace sa::ui
