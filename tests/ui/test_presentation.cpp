// Presentation mode and the window's text size, offscreen on a 1920 × 1080 screen:
// F11 goes full screen with chart text of 18 px or more, thicker lines and only the
// running law's gains, and back; Ctrl+= / Ctrl+- / Ctrl+0 size the whole window's
// text, and the size persists.
#include <QAction>
#include <QApplication>
#include <QDir>
#include <QGroupBox>
#include <QMenuBar>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QToolBar>

#include "AxisLabels.h"
#include "OffscreenScreen.h"
#include "plot/ChartPanel.h"
#include "settings/ControlPanel.h"
#include "views/ArmView.h"
#include "window/MainWindow.h"
#include "window/Presentation.h"

using namespace sa;
using sa::ui::MainWindow;
using sa::ui::Presentation;

namespace {

// The largest tick label on any chart, px, as drawn.
double chartLabelPixels(MainWindow& w) {
    double px = 0;
    for (int c = 0; c < ui::ChartPanel::ChartCount; ++c)
        px = std::max(
            px, sa::test::axisLabels(w.charts().plot(ui::ChartPanel::Chart(c)).widget()).pixelSize);
    return px;
}

bool sectionShown(MainWindow& w, const char* name) {
    auto* box = w.controls().findChild<QGroupBox*>(name);
    return box && !box->isHidden();
}

void showActive(MainWindow& w) {
    w.show();
    w.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&w));
}

}  // namespace

class TestPresentation : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }
    void init() {
        // Every warning fails but the offscreen platform's own, which it gives each time
        // the window's size hints change (the text size does that).
        QTest::failOnWarning(
            QRegularExpression("^(?!This plugin does not support propagateSizeHints).*"));
        QSettings().clear();
    }

    void f11PresentsAndComesBack() {
        MainWindow w(false);
        showActive(w);
        QCoreApplication::processEvents();
        const double normalPx = chartLabelPixels(w);
        QVERIFY(normalPx > 0 && normalPx < 18);
        QVERIFY(sectionShown(w, "plant") && sectionShown(w, "nftsmc"));
        const double pointSize = w.font().pointSizeF();

        QTest::keyClick(&w, Qt::Key_F11);
        QVERIFY(w.presentation().presenting());
        QTRY_VERIFY(w.isFullScreen());
        QCoreApplication::processEvents();
        QVERIFY2(chartLabelPixels(w) >= 18, qPrintable(QString::number(chartLabelPixels(w))));
        QVERIFY(w.presentation().chartTextPixels() >= 18);
        QVERIFY(w.font().pointSizeF() >= 1.4 * pointSize);
        QVERIFY(w.arm().lineScale() > 1.5);
        // The settings: the controller and the running law's gains, nothing else.
        QVERIFY(sectionShown(w, "controller") && sectionShown(w, "nftsmc") &&
                sectionShown(w, "reaching"));
        for (const char* other :
             {"plant", "arm", "loop", "initial", "disturbance", "fuzzy", "tsmc"})
            QVERIFY2(!sectionShown(w, other), other);
        // The View menu's entry says so.
        auto* entry = w.findChild<QAction*>("presentation");
        QVERIFY(entry && entry->isChecked());

        QTest::keyClick(&w, Qt::Key_F11);
        QVERIFY(!w.presentation().presenting());
        QTRY_VERIFY(!w.isFullScreen());
        QCoreApplication::processEvents();
        QCOMPARE(chartLabelPixels(w), normalPx);
        QCOMPARE(w.font().pointSizeF(), pointSize);
        QVERIFY(sectionShown(w, "plant"));
        QVERIFY(!entry->isChecked());
    }

    void ctrlKeysSizeTheTextAndItPersists() {
        double bigger = 0;
        {
            MainWindow w(true);
            showActive(w);
            const double pointSize = w.font().pointSizeF();
            const double chart = w.presentation().chartTextPixels();
            QTest::keyClick(&w, Qt::Key_Equal, Qt::ControlModifier);
            QTest::keyClick(&w, Qt::Key_Equal, Qt::ControlModifier);
            QCOMPARE(w.presentation().textScale(),
                     Presentation::kTextStep * Presentation::kTextStep);
            QVERIFY(w.font().pointSizeF() > 1.3 * pointSize);
            QVERIFY(w.presentation().chartTextPixels() > 1.3 * chart);
            QTest::keyClick(&w, Qt::Key_Minus, Qt::ControlModifier);
            QCOMPARE(w.presentation().textScale(), Presentation::kTextStep);
            QTest::keyClick(&w, Qt::Key_0, Qt::ControlModifier);
            QCOMPARE(w.presentation().textScale(), 1.0);
            QCOMPARE(w.font().pointSizeF(), pointSize);
            QTest::keyClick(&w, Qt::Key_Equal, Qt::ControlModifier);
            bigger = w.font().pointSizeF();
            w.close();  // saves the settings
        }
        QCOMPARE(QSettings().value("view/textScale").toDouble(), Presentation::kTextStep);
        MainWindow again(true);
        QCOMPARE(again.presentation().textScale(), Presentation::kTextStep);
        QCOMPARE(again.font().pointSizeF(), bigger);
    }

    // Run turns into Pause and back without moving Step and Reset from under the pointer,
    // at the normal text size and at a larger one.
    void runAndPauseTakeOneWidth() {
        MainWindow w(false);
        showActive(w);
        auto* bar = w.findChild<QToolBar*>("simulationToolbar");
        QVERIFY(bar);
        QWidget* reset = bar->widgetForAction(bar->actions().at(2));
        QVERIFY(reset);
        for (int larger = 0; larger < 3; ++larger) {
            if (larger) QTest::keyClick(&w, Qt::Key_Equal, Qt::ControlModifier);
            QApplication::processEvents();
            const int paused = reset->x();
            w.setRunning(true);
            QApplication::processEvents();
            QCOMPARE(reset->x(), paused);
            w.setRunning(false);
            QApplication::processEvents();
            QCOMPARE(reset->x(), paused);
        }
    }

    void viewMenuTogglesDocksToolbarAndCharts() {
        MainWindow w(false);
        showActive(w);
        QMenu* view = nullptr;
        for (QAction* a : w.menuBar()->actions())
            if (a->menu() && a->text().remove('&') == "View") view = a->menu();
        QVERIFY(view);
        QStringList entries;
        for (QAction* a : view->actions()) entries << a->text().remove('&');
        for (const char* e :
             {"Presentation mode", "Larger text", "Smaller text", "Normal text size", "Settings",
              "Type-2 fuzzy model", "Simulation", "Charts"})
            QVERIFY2(entries.contains(e), qPrintable(entries.join(", ")));
        auto* phase = w.findChild<QAction*>("chart.phase");
        QVERIFY(phase);
        QWidget* chart = w.charts().plot(ui::ChartPanel::Phase).widget();
        QVERIFY(chart->isVisible());
        phase->trigger();
        QVERIFY(!chart->isVisible());
        phase->trigger();
        QVERIFY(chart->isVisible());
    }
};

int main(int argc, char** argv) {
    // A 1920 × 1080 screen, the lecture hall's projector.
    QTemporaryDir dir;
    if (!sa::test::useOffscreenScreen("1920x1080", dir)) return 2;
    QApplication app(argc, argv);
    QApplication::setOrganizationName("slidingarm-test");
    TestPresentation t;
    return QTest::qExec(&t, argc, argv);
}

#include "test_presentation.moc"
