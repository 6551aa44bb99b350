// MainWindow's Robustness map: its dock, and a clicked cell added as a run.
#include <QDockWidget>
#include <QStatusBar>

#include "run/RunSet.h"
#include "settings/ControlPanel.h"
#include "tools/RobustnessMap.h"
#include "window/MainWindow.h"

namespace sa::ui {

void MainWindow::showRobustnessMap() {
    if (robustness_ == nullptr) {
        robustness_ = new RobustnessMap;
        robustness_->currentScenario = [this] { return controls_->scenario(); };
        connect(robustness_, &RobustnessMap::runChosen, this, [this](int cell) {
            if (const auto s = robustness_->scenarioOfCell(std::size_t(cell)))
                addScenarioRun(*s, robustness_->nameOfCell(std::size_t(cell)));
        });
        auto* dock = new QDockWidget(tr("Robustness map"), this);
        dock->setObjectName(QStringLiteral("robustnessDock"));
        dock->setWidget(robustness_);
        addDockWidget(Qt::RightDockWidgetArea, dock);
        dock->setFloating(true);  // the map wants room the charts need
        dock->resize(760, 620);
    }
    auto* dock = qobject_cast<QDockWidget*>(robustness_->parentWidget());
    if (dock != nullptr) {
        dock->show();
        dock->raise();
    }
}

void MainWindow::addScenarioRun(const Scenario& s, const QString& name) {
    if (!sim_) return;
    if (runs_.size() >= RunSet::kMaxRuns) {
        statusBar()->showMessage(tr("At most %1 runs side by side").arg(RunSet::kMaxRuns), 6000);
        return;
    }
    worker().addRun(s, name.toStdString());
}

}  // namespace sa::ui
