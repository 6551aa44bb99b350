// MainWindow's lessons: setting the window up for one, and the dock that explains it.
#include <QDockWidget>

#include "ArmView.h"
#include "ControlPanel.h"
#include "FuzzyView.h"
#include "LessonPanel.h"
#include "Lessons.h"
#include "MainWindow.h"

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
        addDockWidget(Qt::RightDockWidgetArea, lessonDock_);
    }
    setRunning(false);
    clearCursor();
    // The first run is the scenario the others' names are told against.
    base_ = runs.front();
    controls_->setScenario(base_);
    std::vector<std::pair<Scenario, std::string>> list;
    for (const Scenario& s : runs) list.emplace_back(s, nameOf(s));
    worker().replaceRuns(list);
    arm_->setArm(base_.arm);
    fuzzy_->setModel(base_.arm, base_.fuzzy);
    reset();
    setTimeWindow(lesson.timeWindow);
    setSpeed(1.0);
    lessonPanel_->show(index);
    lessonDock_->show();
    lessonDock_->raise();
    setRunning(true);
}

}  // namespace sa::ui
