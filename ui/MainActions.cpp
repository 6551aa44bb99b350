// The window's toolbar and menus, and what their file actions do.
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>
#include <QToolBar>

#include "ChartPanel.h"
#include "ControlPanel.h"
#include "Export.h"
#include "MainWindow.h"
#include "io/ScenarioIo.h"

#ifndef SLIDINGARM_VERSION
#define SLIDINGARM_VERSION "unknown"
#endif

namespace sa::ui {

namespace {
// Speeds on offer; 0 is "as fast as possible".
constexpr double kSpeeds[] = {0.1, 0.25, 0.5, 1.0, 2.0, 5.0, 10.0, 0.0};
}  // namespace

void MainWindow::buildActions() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(tr("&Open scenario…"), QKeySequence::Open, this, &MainWindow::openScenario);
    file->addAction(tr("&Save scenario as…"), QKeySequence::Save, this,
                    &MainWindow::saveScenarioAs);
    QMenu* presets = file->addMenu(tr("&Presets"));
    for (const io::PresetInfo& p : io::presets()) {
        QAction* a = presets->addAction(p.name);
        a->setToolTip(p.description);
        a->setStatusTip(p.description);
        connect(a, &QAction::triggered, this, [this, name = p.name] {
            QString error;
            if (!loadScenario(":" + name, &error)) QMessageBox::warning(this, tr("Preset"), error);
        });
    }
    file->addSeparator();
    file->addAction(tr("Export run as &CSV…"), QKeySequence(tr("Ctrl+E")), this,
                    &MainWindow::exportCsv);
    file->addAction(tr("Export c&harts (PNG, SVG, PDF)…"), QKeySequence(tr("Ctrl+Shift+E")), this,
                    &MainWindow::exportCharts);
    file->addSeparator();
    file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

    QMenu* simMenu = menuBar()->addMenu(tr("&Simulation"));
    runAction_ = simMenu->addAction(tr("Run"));
    runAction_->setCheckable(true);
    runAction_->setShortcut(Qt::Key_Space);
    connect(runAction_, &QAction::toggled, this, [this](bool on) { setRunning(on); });
    QAction* stepAction =
        simMenu->addAction(tr("S&tep"), QKeySequence(Qt::Key_Period), this, &MainWindow::step);
    stepAction->setToolTip(tr("One control period (.)"));
    QAction* resetAction =
        simMenu->addAction(tr("&Reset"), QKeySequence(tr("Ctrl+R")), this, &MainWindow::reset);

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&About slidingarm"), this, &MainWindow::about);
    help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);

    QToolBar* bar = addToolBar(tr("Simulation"));
    bar->setObjectName("simulationToolbar");
    bar->addAction(runAction_);
    bar->addAction(stepAction);
    bar->addAction(resetAction);
    bar->addSeparator();
    bar->addWidget(new QLabel(tr(" Speed ")));
    speedBox_ = new QComboBox;
    speedBox_->setObjectName("speed");
    for (double v : kSpeeds) speedBox_->addItem(v > 0 ? QString("%1×").arg(v) : tr("max"), v);
    speedBox_->setCurrentIndex(3);
    connect(speedBox_, &QComboBox::currentIndexChanged, this,
            [this](int i) { setSpeed(speedBox_->itemData(i).toDouble()); });
    bar->addWidget(speedBox_);
    bar->addWidget(new QLabel(tr("  Time window ")));
    windowBox_ = new QDoubleSpinBox;
    windowBox_->setObjectName("timeWindow");
    // The charts draw from the run's history, which keeps at least 60 s after its cap.
    windowBox_->setRange(0.5, 60.0);
    windowBox_->setSuffix(" s");
    windowBox_->setValue(kDefaultWindowSeconds);
    windowSeconds_ = windowBox_->value();
    connect(windowBox_, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        windowSeconds_ = v;
        dirty_ = true;
    });
    bar->addWidget(windowBox_);
}

void MainWindow::openScenario() {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open scenario"), {},
                                                      tr("Scenarios (*.json);;All files (*)"));
    if (path.isEmpty()) return;
    QString error;
    if (!loadScenario(path, &error)) QMessageBox::warning(this, tr("Open scenario"), error);
}

void MainWindow::saveScenarioAs() {
    const QString path = QFileDialog::getSaveFileName(this, tr("Save scenario"), "scenario.json",
                                                      tr("Scenarios (*.json)"));
    if (path.isEmpty()) return;
    QString error;
    if (!io::saveScenario(path, controls_->scenario(), {}, &error))
        QMessageBox::warning(this, tr("Save scenario"), error);
}

void MainWindow::exportCsv() {
    const QString path =
        QFileDialog::getSaveFileName(this, tr("Export run"), "trajectory.csv", tr("CSV (*.csv)"));
    if (path.isEmpty()) return;
    QString error;
    if (!writeRunCsv(history_.samples(), path, &error))
        QMessageBox::warning(this, tr("Export run"), error);
    else
        statusBar()->showMessage(
            tr("%1 samples written to %2%3")
                .arg(history_.samples().size())
                .arg(path, history_.truncated() ? tr(" (the oldest were dropped at the cap)")
                                                : QString()),
            6000);
}

void MainWindow::exportCharts() {
    const QString path = QFileDialog::getSaveFileName(this, tr("Export charts"), "charts.png",
                                                      tr("PNG (*.png);;SVG (*.svg);;PDF (*.pdf)"));
    if (path.isEmpty()) return;
    refreshFrame();
    QString error;
    if (!writeWidgetImage(*charts_, path, &error))
        QMessageBox::warning(this, tr("Export charts"), error);
}

void MainWindow::about() {
    QMessageBox::about(
        this, tr("About slidingarm"),
        tr("<h3>slidingarm %1</h3><p>A two-link arm simulated with Bullet under the type-2 "
           "fuzzy nonsingular fast terminal sliding mode controller of <i>Nonsingular Fast "
           "Terminal Sliding Mode Controller for a Robotic System: A Fuzzy Approach</i>, with "
           "FSMC, TSMC and other laws for comparison.</p>"
           "<p>Cite: L. Alnufaie, \"Nonsingular Fast Terminal Sliding Mode Controller for a "
           "Robotic System: A Fuzzy Approach\", <i>IEEE Access</i>, vol. 11, pp. 75522–75527, "
           "2023, doi:10.1109/ACCESS.2023.3288000.</p>"
           "<p>Licence: MIT (the slidingarm authors). Built with Qt %2, Bullet and Eigen.</p>")
            .arg(SLIDINGARM_VERSION, qVersion()));
}

void MainWindow::setTimeWindow(double seconds) {
    windowBox_->setValue(seconds);
}

}  // namespace sa::ui
