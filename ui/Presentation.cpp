#include "Presentation.h"

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QMenu>
#include <QSignalBlocker>
#include <QToolBar>
#include <algorithm>

#include "ArmView.h"
#include "ChartPanel.h"
#include "ControlPanel.h"
#include "MainWindow.h"

namespace sa::ui {

Presentation::Presentation(MainWindow& w) : QObject(&w), w_(w) {
    menu_ = new QMenu(tr("&View"), &w);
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
    w.addActions({present_, larger, smaller, normal});

    menu_->addSeparator();
    for (QDockWidget* d : w.findChildren<QDockWidget*>()) menu_->addAction(d->toggleViewAction());
    for (QToolBar* t : w.findChildren<QToolBar*>()) menu_->addAction(t->toggleViewAction());
    QMenu* charts = menu_->addMenu(tr("&Charts"));
    for (int c = 0; c < ChartPanel::State; ++c) {  // State follows the law, not a menu
        Plot& plot = w.charts().plot(ChartPanel::Chart(c));
        QAction* a = charts->addAction(plot.title());
        a->setObjectName(QString("chart.") + ChartPanel::stem(ChartPanel::Chart(c)));
        a->setCheckable(true);
        a->setChecked(true);
        connect(a, &QAction::toggled, plot.widget(), &QWidget::setVisible);
    }
    apply();
}

void Presentation::setPresenting(bool on) {
    if (on == presenting_) return;
    presenting_ = on;
    {
        const QSignalBlocker block(present_);
        present_->setChecked(on);
    }
    if (on) {
        wasMaximized_ = w_.isMaximized();
        w_.showFullScreen();
    } else if (wasMaximized_) {
        w_.showMaximized();
    } else {
        w_.showNormal();
    }
    apply();
    // The settings' rows grew with the text: the dock grows with them.
    if (auto* settings = w_.findChild<QDockWidget*>("settingsDock"); settings && on)
        w_.resizeDocks({settings}, {settings->widget()->sizeHint().width()}, Qt::Horizontal);
}

void Presentation::setTextScale(double k) {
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
    w_.setFont(f);
    chartPixels_ = QFontInfo(desktop).pixelSize() * k;
    if (presenting_) chartPixels_ = std::max(chartPixels_, kPresentationChartPixels * scale_);
    w_.charts().setStyle(chartPixels_, presenting_ ? kPresentationPen : 1.0);
    w_.arm().setLineScale(presenting_ ? kPresentationArmLines : 1.0);
    w_.controls().setGainsOnly(presenting_);
}

}  // namespace sa::ui
