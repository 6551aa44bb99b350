#include "window/Presentation.h"

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QMainWindow>
#include <QMenu>
#include <QScreen>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalBlocker>
#include <QStatusBar>
#include <QToolBar>
#include <algorithm>
#include <utility>

#include "plot/ChartPanel.h"
#include "settings/ControlPanel.h"
#include "views/ArmView.h"

namespace sa::ui {

Presentation::Presentation(PresentedWindow w) : QObject(&w.window), w_(std::move(w)) {
    menu_ = new QMenu(tr("&View"), &w_.window);
    present_ = menu_->addAction(tr("&Presentation mode"));
    present_->setObjectName("presentation");
    present_->setCheckable(true);
    present_->setShortcut(Qt::Key_F11);
    present_->setStatusTip(tr("Full screen, larger text and lines, only the running law's gains"));
    connect(present_, &QAction::toggled, this, &Presentation::setPresenting);
    menu_->addSeparator();
    QAction* larger =
        menu_->addAction(tr("&Larger text"), this, [this] { setTextScale(scale_ * kTextStep); });
    larger->setObjectName("largerText");
    // Ctrl+= is Ctrl++ without Shift on most keyboards.
    larger->setShortcuts({QKeySequence(Qt::CTRL | Qt::Key_Equal), QKeySequence::ZoomIn});
    QAction* smaller =
        menu_->addAction(tr("&Smaller text"), this, [this] { setTextScale(scale_ / kTextStep); });
    smaller->setObjectName("smallerText");
    smaller->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Minus));  // also QKeySequence::ZoomOut
    QAction* normal =
        menu_->addAction(tr("&Normal text size"), this, [this] { setTextScale(1.0); });
    normal->setObjectName("normalText");
    normal->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_0));
    // Shortcuts of a menu's actions work while the menu is closed only if the window has them.
    w_.window.addActions({present_, larger, smaller, normal});

    menu_->addSeparator();
    for (QDockWidget* d : w_.window.findChildren<QDockWidget*>())
        menu_->addAction(d->toggleViewAction());
    for (QToolBar* t : w_.window.findChildren<QToolBar*>()) menu_->addAction(t->toggleViewAction());
    QMenu* charts = menu_->addMenu(tr("&Charts"));
    ChartPanel* panel = &w_.charts;
    for (int c = 0; c < ChartPanel::State; ++c) {  // State follows the law, not a menu
        const auto chart = ChartPanel::Chart(c);
        QAction* a = charts->addAction(panel->plot(chart).title());
        a->setObjectName(QString("chart.") + ChartPanel::stem(chart));
        a->setCheckable(true);
        a->setChecked(true);
        connect(a, &QAction::triggered, panel,
                [panel, chart](bool on) { panel->setWanted(chart, on); });
        chartActions_.push_back(a);
    }
    connect(panel, &ChartPanel::shownChanged, this, &Presentation::showCharts);
    apply();
}

// The menu shows what the grid shows; a chart it had no room for is named once.
void Presentation::showCharts() {
    ChartPanel& panel = w_.charts;
    for (int c = 0; c < int(chartActions_.size()); ++c) {
        const QSignalBlocker block(chartActions_[c]);
        chartActions_[c]->setChecked(panel.shown(ChartPanel::Chart(c)));
    }
    QStringList out;
    for (ChartPanel::Chart c : panel.crowdedOut())
        if (c != ChartPanel::State) out << panel.plot(c).title();
    const QString said = out.join(", ");
    if (said == crowdedSaid_) return;
    crowdedSaid_ = said;
    // What was said of the charts before is no longer true: it goes (another message stays).
    if (w_.window.statusBar()->currentMessage() == crowdedMessage_)
        w_.window.statusBar()->clearMessage();
    crowdedMessage_.clear();
    if (said.isEmpty()) return;
    // Why the text did not grow stays: the charts it names are the ones waiting now.
    if (!refusedMessage_.isEmpty() && w_.window.statusBar()->currentMessage() == refusedMessage_)
        return;
    crowdedMessage_ = tr("No room for %1 at this text size: View → Charts shows it in place of "
                         "the chart chosen longest ago")
                          .arg(said);
    w_.window.statusBar()->showMessage(crowdedMessage_, 15000);
}

void Presentation::setPresenting(bool on) {
    if (on == presenting_) return;
    presenting_ = on;
    forgetRefusal();
    {
        const QSignalBlocker block(present_);
        present_->setChecked(on);
    }
    if (on) {
        wasMaximized_ = w_.window.isMaximized();
        w_.window.showFullScreen();
    } else if (wasMaximized_) {
        w_.window.showMaximized();
    } else {
        w_.window.showNormal();
    }
    apply();
}

// Why the text did not grow is no longer true once it changes again.
void Presentation::forgetRefusal() {
    if (!refusedMessage_.isEmpty() && w_.window.statusBar()->currentMessage() == refusedMessage_)
        w_.window.statusBar()->clearMessage();
    refusedMessage_.clear();
}

void Presentation::setTextScale(double k) {
    forgetRefusal();
    scale_ = std::clamp(k, kMinTextScale, kMaxTextScale);
    if (std::abs(scale_ - 1.0) < 1e-3) scale_ = 1.0;  // Ctrl+= then Ctrl+- is normal again
    apply();
}

void Presentation::apply() {
    const double k = scale_ * (presenting_ ? kPresentationScale : 1.0);
    const QFont desktop = QApplication::font();
    QFont f = desktop;
    if (desktop.pointSizeF() > 0)
        f.setPointSizeF(desktop.pointSizeF() * k);
    else
        f.setPixelSize(std::max(1, qRound(desktop.pixelSize() * k)));
    w_.window.setFont(f);
    chartPixels_ = QFontInfo(desktop).pixelSize() * k;
    if (presenting_) chartPixels_ = std::max(chartPixels_, kPresentationChartPixels * scale_);
    w_.charts.setStyle(chartPixels_, presenting_ ? kPresentationPen : 1.0);
    w_.arm.setLineScale(presenting_ ? kPresentationArmLines : 1.0);
    w_.controls.setGainsOnly(presenting_);
    // The settings' rows grew with the text: the dock is never narrower than they are
    // (they wrap their fields under their labels first), so no unit is cut.
    // Queued: after the rows have fitted their boxes to the new text (ControlPanel).
    QMetaObject::invokeMethod(this, &Presentation::fitSettings, Qt::QueuedConnection);
    // Full screen ignores the window's least height, and larger text would raise it past a
    // small screen: the charts that fit, not all squeezed (the others wait in View → Charts).
    w_.charts.setFitRows(presenting_ || scale_ > 1.0);
}

void Presentation::fitSettings() {
    auto* settings = w_.window.findChild<QDockWidget*>("settingsDock");
    auto* scroll = settings ? qobject_cast<QScrollArea*>(settings->widget()) : nullptr;
    if (!scroll) return;
    const int need = w_.controls.minimumSizeHint().width() +
                     scroll->verticalScrollBar()->sizeHint().width() + 2 * scroll->frameWidth();
    scroll->setMinimumWidth(presenting_ ? std::max(w_.settingsWidth, need) : w_.settingsWidth);
    // The text's new size laid out (and the dock widened): the window stays on its screen.
    QMetaObject::invokeMethod(&w_.window, w_.keepOnScreen, Qt::QueuedConnection);
    QMetaObject::invokeMethod(this, &Presentation::fitScreen, Qt::QueuedConnection);
}

// Text so large that the window's least size passes its screen: a window manager that
// keeps it full screen would squeeze every panel below its minimum, one that cannot (or
// none) leaves it hanging off the screen. A step back, until it fits or is normal.
void Presentation::fitScreen() {
    const QScreen* screen = w_.window.screen();
    if (!screen || scale_ <= 1.0) return;
    const QSize avail = screen->availableGeometry().size();
    const QSize least = w_.window.minimumSizeHint().expandedTo(w_.window.minimumSize());
    if (least.width() <= avail.width() && least.height() <= avail.height()) return;
    setTextScale(std::max(1.0, scale_ / kTextStep));
    refusedMessage_ = tr("No room for larger text: the window would not fit its screen");
    w_.window.statusBar()->showMessage(refusedMessage_, 8000);
}

}  // namespace sa::ui
