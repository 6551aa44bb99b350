#include "window/MainActions.h"

#include <QAbstractSpinBox>
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QKeyEvent>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QSignalBlocker>
#include <QStatusBar>
#include <QToolBar>
#include <QToolButton>
#include <algorithm>

#include "export/FigureActions.h"
#include "export/RunCsv.h"
#include "io/ExportRecord.h"
#include "io/ScenarioIo.h"
#include "plot/ChartPanel.h"
#include "runs/RunRecord.h"
#include "settings/ControlPanel.h"
#include "tools/HelpPages.h"
#include "tools/Lessons.h"
#include "window/MainWindow.h"
#include "window/Presentation.h"
#include "window/SteadyWidth.h"

#ifndef SLIDINGARM_VERSION
#define SLIDINGARM_VERSION "unknown"
#endif

namespace sa::ui {

WindowMenus* addMenus(MainWindow& w) {
    return new MainActions(w);
}

MainActions::MainActions(MainWindow& w) : QObject(&w), w_(w) {
    buildMenus();
    buildToolbar();
    presentation_ = new Presentation({w, w.charts(), w.arm(), w.controls(),
                                      MainWindow::kSettingsWidth, [&w] { w.keepOnScreen(); }});
    w_.menuBar()->insertMenu(help_->menuAction(), presentation_->menu());
    // A number field takes every plain key it is offered, Space included, ahead of
    // the window's shortcuts; this filter sees the keys first.
    qApp->installEventFilter(this);
}

MainActions::~MainActions() = default;

void MainActions::buildMenus() {
    QMenu* file = w_.menuBar()->addMenu(tr("&File"));
    file->addAction(tr("&Open scenario…"), QKeySequence::Open, this, &MainActions::openScenario);
    file->addAction(tr("&Save scenario as…"), QKeySequence::Save, this,
                    &MainActions::saveScenarioAs);
    QMenu* presets = file->addMenu(tr("&Presets"));
    for (const io::PresetInfo& p : io::presets()) {
        QAction* a = presets->addAction(p.name);
        a->setToolTip(p.description);
        a->setStatusTip(p.description);
        connect(a, &QAction::triggered, this, [this, name = p.name] {
            QString error;
            if (!w_.loadScenario(":" + name, &error))
                QMessageBox::warning(&w_, tr("Preset"), error);
        });
    }
    file->addSeparator();
    file->addAction(tr("Export the selected run as &CSV…"), QKeySequence(tr("Ctrl+E")), this,
                    &MainActions::exportCsv);
    file->addAction(tr("Export &all runs as CSV…"), this, &MainActions::exportAllCsv);
    figures_ = new FigureActions(w_, file);  // export charts, record a clip
    file->addSeparator();
    file->addAction(tr("&Quit"), QKeySequence::Quit, &w_, &QWidget::close);

    QMenu* sim = w_.menuBar()->addMenu(tr("&Simulation"));
    run_ = sim->addAction(tr("Run"));
    run_->setObjectName("run");
    // Not checkable: its label says what a click does ("Pause" while running), so a tick
    // beside it in the menu ("✓ Pause") would say the opposite.
    run_->setShortcut(Qt::Key_Space);
    run_->setToolTip(tr("Run or pause (Space)"));
    connect(run_, &QAction::triggered, &w_, [this] { w_.setRunning(!running_); });
    step_ = sim->addAction(tr("S&tep"), &w_, &MainWindow::step);
    step_->setObjectName("step");
    // "." is a number field's decimal point; Ctrl+. steps from there too.
    step_->setShortcuts({QKeySequence(Qt::Key_Period), QKeySequence(Qt::CTRL | Qt::Key_Period)});
    step_->setToolTip(tr("One control period (. or Ctrl+.)"));
    reset_ = sim->addAction(tr("&Reset"), QKeySequence(tr("Ctrl+R")), &w_, &MainWindow::reset);
    reset_->setObjectName("reset");
    sim->addSeparator();
    sim->addAction(tr("Ro&bustness map…"), QKeySequence(tr("Ctrl+M")), &w_,
                   &MainWindow::showRobustnessMap);
    sim->addAction(tr("T&une the selected run…"), QKeySequence(tr("Ctrl+T")), &w_,
                   &MainWindow::showTuner)
        ->setObjectName("tune");
    sim->addAction(tr("&Study…"), &w_, &MainWindow::showStudy)->setObjectName("study");

    help_ = w_.menuBar()->addMenu(tr("&Help"));
    help_->addAction(tr("&User guide"), QKeySequence::HelpContents, this,
                     [this] { showUserGuide(w_); });
    help_->addAction(tr("&Keyboard shortcuts"), QKeySequence(tr("Ctrl+/")), this,
                     [this] { showShortcuts(w_); });
    QMenu* lessonMenu = help_->addMenu(tr("&Lessons"));
    lessonMenu->setObjectName("lessonsMenu");
    for (std::size_t i = 0; i < lessons().size(); ++i)
        lessonMenu->addAction(QStringLiteral("&%1  %2").arg(i + 1).arg(lessons()[i].title), &w_,
                              [this, i] { w_.openLesson(int(i)); });
    help_->addSeparator();
    help_->addAction(tr("&About slidingarm"), this, &MainActions::about);
    help_->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);
}

void MainActions::buildToolbar() {
    QToolBar* bar = w_.addToolBar(tr("Simulation"));
    bar->setObjectName("simulationToolbar");
    bar->addAction(run_);
    if (auto* b = qobject_cast<QToolButton*>(bar->widgetForAction(run_)))
        new SteadyWidth(b, {tr("Run"), tr("Pause")});
    bar->addAction(step_);
    bar->addAction(reset_);
    bar->addSeparator();
    bar->addWidget(new QLabel(tr(" Speed ")));
    speedBox_ = new QComboBox;
    speedBox_->setObjectName("speed");
    for (double v : kSpeeds) speedBox_->addItem(v > 0 ? QString("%1×").arg(v) : tr("max"), v);
    speedBox_->setCurrentIndex(speedBox_->findData(1.0));
    connect(speedBox_, &QComboBox::currentIndexChanged, this,
            [this](int i) { w_.setSpeed(speedBox_->itemData(i).toDouble()); });
    bar->addWidget(speedBox_);
    bar->addWidget(new QLabel(tr("  Time window ")));
    windowBox_ = new QDoubleSpinBox;
    windowBox_->setObjectName("timeWindow");
    windowBox_->setRange(MainWindow::kMinWindowSeconds, MainWindow::kMaxWindowSeconds);
    windowBox_->setSuffix(" s");
    windowBox_->setValue(MainWindow::kDefaultWindowSeconds);
    connect(windowBox_, &QDoubleSpinBox::valueChanged, &w_, &MainWindow::setTimeWindow);
    bar->addWidget(windowBox_);
}

bool MainActions::eventFilter(QObject* watched, QEvent* e) {
    if (e->type() != QEvent::ShortcutOverride && e->type() != QEvent::KeyPress) return false;
    auto* field = qobject_cast<QAbstractSpinBox*>(watched);
    if (!field || field->window() != &w_) return false;
    const auto* key = static_cast<QKeyEvent*>(e);
    if (key->modifiers() != Qt::NoModifier) return false;
    switch (key->key()) {
        case Qt::Key_Space:
            // A number holds no space: Space stays run/pause. Claimed as an override,
            // it comes back as a key press, which runs or pauses here.
            if (e->type() == QEvent::ShortcutOverride)
                e->accept();
            else if (!key->isAutoRepeat())
                run_->trigger();
            return true;
        case Qt::Key_Escape:
            if (e->type() == QEvent::KeyPress) field->clearFocus();
            return e->type() == QEvent::KeyPress;
        default:
            return false;
    }
}

void MainActions::showRunning(bool on) {
    running_ = on;
    run_->setText(on ? tr("Pause") : tr("Run"));
}

bool MainActions::showsRunning() const {
    return running_;
}

void MainActions::showRunnable(bool on) {
    run_->setEnabled(on);
    step_->setEnabled(on);
    run_->setToolTip(on ? tr("Run or pause (Space)")
                        : tr("The run is over (loop.duration reached, or diverged): Reset "
                             "(Ctrl+R) to start again"));
}

void MainActions::showSpeed(double factor) {
    const int i = speedBox_->findData(factor);
    if (i < 0 || i == speedBox_->currentIndex()) return;
    const QSignalBlocker block(speedBox_);
    speedBox_->setCurrentIndex(i);
}

void MainActions::showTimeWindow(double seconds) {
    if (windowBox_->value() == seconds) return;  // typed there: leave the text being edited
    const QSignalBlocker block(windowBox_);
    windowBox_->setValue(seconds);
}

void MainActions::openScenario() {
    const QString path = QFileDialog::getOpenFileName(&w_, tr("Open scenario"), {},
                                                      tr("Scenarios (*.json);;All files (*)"));
    if (path.isEmpty()) return;
    QString error;
    if (!w_.loadScenario(path, &error)) QMessageBox::warning(&w_, tr("Open scenario"), error);
}

void MainActions::saveScenarioAs() {
    const QString path = QFileDialog::getSaveFileName(&w_, tr("Save scenario"), "scenario.json",
                                                      tr("Scenarios (*.json)"));
    if (path.isEmpty()) return;
    QString error;
    if (!io::saveScenario(path, w_.controls().scenario(), {}, &error))
        QMessageBox::warning(&w_, tr("Save scenario"), error);
}

void MainActions::exportCsv() {
    const QString path =
        QFileDialog::getSaveFileName(&w_, tr("Export run"), "trajectory.csv", tr("CSV (*.csv)"));
    if (path.isEmpty()) return;
    const RunHistory& history = w_.history();
    QString error;
    QByteArray record;
    if (const RunView* r = w_.runs().selected()) {
        io::ExportRecord what = recordRun(*r, "trajectory");
        what.files = {QFileInfo(path).fileName().toStdString()};
        record = io::exportRecordJson(what);
    }
    if (!writeRunCsv(history.samples(), path, &error, record))
        QMessageBox::warning(&w_, tr("Export run"), error);
    else
        w_.statusBar()->showMessage(
            tr("%1 samples written to %2 (what made them: %3)%4")
                .arg(history.samples().size())
                .arg(path, QFileInfo(io::recordPathFor(path)).fileName(),
                     history.truncated() ? tr(" (the oldest were dropped at the cap)") : QString()),
            6000);
}

void MainActions::exportAllCsv() {
    const QString path =
        QFileDialog::getSaveFileName(&w_, tr("Export all runs"), "runs.csv", tr("CSV (*.csv)"));
    if (path.isEmpty()) return;
    QString error;
    // Every run is in the table, shown or not.
    io::ExportRecord what = recordRuns(w_.runs(), "runs", 0.0, w_.simTime(), true);
    what.files = {QFileInfo(path).fileName().toStdString()};
    if (!writeRunsCsv(w_.runs(), path, &error, io::exportRecordJson(what)))
        QMessageBox::warning(&w_, tr("Export all runs"), error);
    else
        w_.statusBar()->showMessage(tr("%1 runs, %2 samples written to %3 (what made them: %4)")
                                        .arg(w_.runs().size())
                                        .arg(w_.runs().samplesHeld())
                                        .arg(path, QFileInfo(io::recordPathFor(path)).fileName()),
                                    6000);
}

void MainActions::about() {
    QMessageBox::about(
        &w_, tr("About slidingarm"),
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

}  // namespace sa::ui
