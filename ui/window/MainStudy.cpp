// MainWindow's Study panel: a finished study opened in a dock, each tuned law added as a run.
#include <QDockWidget>
#include <QFileInfo>
#include <QMessageBox>

#include "io/ScenarioIo.h"
#include "tools/StudyPanel.h"
#include "window/MainWindow.h"

namespace sa::ui {

void MainWindow::showStudy() {
    auto* panel = findChild<StudyPanel*>(QStringLiteral("studyPanel"));
    if (panel == nullptr) {
        panel = new StudyPanel([this](const QString& path) {
            try {
                addScenarioRun(io::loadScenario(path).scenario,
                               QFileInfo(path).completeBaseName() + tr(", study"));
            } catch (const io::ScenarioError& e) {
                QMessageBox::warning(this, tr("Add as run"), QString::fromUtf8(e.what()));
            }
        });
        panel->setObjectName(QStringLiteral("studyPanel"));
        auto* dock = new QDockWidget(tr("Study"), this);
        dock->setObjectName(QStringLiteral("studyDock"));
        dock->setWidget(panel);
        addDockWidget(Qt::RightDockWidgetArea, dock);
        dock->setFloating(true);  // its chart and table want room the window's charts need
        dock->resize(640, 680);
    }
    if (auto* dock = qobject_cast<QDockWidget*>(panel->parentWidget())) {
        dock->show();
        dock->raise();
    }
}

}  // namespace sa::ui
