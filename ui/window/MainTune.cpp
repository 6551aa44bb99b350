// MainWindow's tuner: the selected run's gains tuned in the background, applied as a new run.
#include <QDockWidget>

#include "tools/TunePanel.h"
#include "window/MainWindow.h"

namespace sa::ui {

void MainWindow::showTuner() {
    if (!tuner_) {
        tuner_ = new TunePanel;
        connect(tuner_, &TunePanel::applyRequested, this, &MainWindow::addScenarioRun);
        auto* dock = new QDockWidget(tr("Tune"), this);
        dock->setObjectName(QStringLiteral("tuneDock"));
        dock->setWidget(tuner_);
        addDockWidget(Qt::RightDockWidgetArea, dock);
        dock->setFloating(true);  // its chart wants room the window's charts need
        dock->resize(520, 640);
    }
    if (const RunView* r = runs_.selected()) tuner_->setRun(r->applied, r->name);
    if (auto* dock = qobject_cast<QDockWidget*>(tuner_->parentWidget())) {
        dock->show();
        dock->raise();
    }
}

}  // namespace sa::ui
