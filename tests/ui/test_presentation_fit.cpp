// Presentation mode on the screens of lecture halls, offscreen: 1280 × 720 (a small
// projector, the default) and 1920 × 1080 (the argument "1920x1080"). Full screen ignores
// the window's least size, so the window itself must keep every part readable: each
// chart shown at no less than its least size with its title, legend, axis titles and tick
// labels whole; the charts that have no room named and swapped in by View → Charts; the
// settings' values with their units whole and no sideways scrolling.
#include <QAbstractSpinBox>
#include <QAction>
#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QScrollArea>
#include <QScrollBar>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <cstring>
#include <vector>

#include "AxisLabels.h"
#include "OffscreenScreen.h"
#include "io/ScenarioIo.h"
#include "plot/ChartPanel.h"
#include "runs/RunList.h"
#include "settings/ControlPanel.h"
#include "sim/Simulation.h"
#include "tools/LessonPanel.h"
#include "window/MainWindow.h"
#include "window/Presentation.h"

using namespace sa;
using sa::ui::ChartPanel;
using sa::ui::MainWindow;

namespace {

QByteArray screenSpec = "1280x720";

// What is wrong with the charts shown, "" if nothing: squeezed below the least size,
// outside the window, over one another, or text not whole.
QString chartsWrong(MainWindow& w) {
    QStringList out;
    std::vector<QRect> taken;
    for (int c = 0; c < ChartPanel::ChartCount; ++c) {
        const auto chart = ChartPanel::Chart(c);
        QWidget* v = w.charts().plot(chart).widget();
        if (!w.charts().shown(chart)) {
            if (v->isVisible())
                out << QString("%1 visible but not placed").arg(ChartPanel::stem(chart));
            continue;
        }
        const QRect r(v->mapTo(&w, QPoint(0, 0)), v->size());
        const QString name =
            QString("%1 (%2×%3)").arg(ChartPanel::stem(chart)).arg(r.width()).arg(r.height());
        if (v->width() < v->minimumWidth() || v->height() < v->minimumHeight())
            out << name + QString(" below its least %1×%2")
                              .arg(v->minimumWidth())
                              .arg(v->minimumHeight());
        if (!w.rect().contains(r)) out << name + " leaves the window";
        for (const QRect& o : taken)
            if (o.intersects(r)) out << name + " overlaps another chart";
        taken.push_back(r);
        const QString axis = chart == ChartPanel::Phase ? "e [rad]" : "t [s]";
        if (const QString bad = sa::test::wholeText(v, {axis}); !bad.isEmpty())
            out << name + ": " + bad;
        const auto labels = sa::test::axisLabels(v);
        for (const QStringList& l : {labels.x, labels.y})
            if (const QString bad = sa::test::checkTicks(l); !bad.isEmpty())
                out << name + ": " + bad;
    }
    return out.join("; ");
}

// What of the settings is cut, "" if nothing: a value's box narrower than its text and
// unit, or a panel wider than its dock (sideways scrolling).
QString settingsWrong(MainWindow& w) {
    QStringList out;
    auto* scroll = qobject_cast<QScrollArea*>(w.findChild<QDockWidget*>("settingsDock")->widget());
    if (scroll->horizontalScrollBar()->isVisible())
        out << QString("the settings scroll sideways (%1 in %2)")
                   .arg(w.controls().width())
                   .arg(scroll->viewport()->width());
    for (QAbstractSpinBox* b : w.controls().findChildren<QAbstractSpinBox*>())
        if (b->isVisible() && b->width() < b->sizeHint().width())
            out << QString("%1 %2 px for %3")
                       .arg(b->objectName())
                       .arg(b->width())
                       .arg(b->sizeHint().width());
    return out.join("; ");
}

void present(MainWindow& w, const std::vector<Sample>& s) {
    QTest::ignoreMessage(QtWarningMsg, "This plugin does not support propagateSizeHints()");
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.setAutoRefresh(false);  // the frames drawn are the test's
    w.presentation().setPresenting(true);
    QTRY_VERIFY(w.isFullScreen());
    QTest::qWait(50);
    w.charts().showSamples(s, 6.0, 16.0);
    QCoreApplication::processEvents();
    w.charts().flushChanges();
}

const std::vector<Sample>& paperSine() {
    static const std::vector<Sample> s = [] {
        sa::Simulation sim(sa::io::loadScenario(":paper-sine").scenario);
        for (int i = 0; i < 16000; ++i) sim.step();
        return sim.recorder().samples();
    }();
    return s;
}

}  // namespace

class TestPresentationFit : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }
    void init() {
        QTest::failOnWarning(
            QRegularExpression("^(?!This plugin does not support propagateSizeHints).*"));
    }

    void everyChartShownIsReadable() {
        MainWindow w(false);
        present(w, paperSine());
        QCOMPARE(w.size(), QSize(w.screen()->geometry().size()));
        const QString wrong = chartsWrong(w);
        QVERIFY2(wrong.isEmpty(), qPrintable(wrong));
        int shown = 0;
        for (int c = 0; c < ChartPanel::State; ++c) shown += w.charts().shown(ChartPanel::Chart(c));
        if (screenSpec == "1280x720") {
            // Two rows: the four chosen first; the phase plane waits in View → Charts.
            QCOMPARE(shown, 4);
            QCOMPARE(w.charts().crowdedOut(), std::vector{ChartPanel::Phase});
            QVERIFY(!w.findChild<QAction*>("chart.phase")->isChecked());
            QVERIFY(w.statusBar()->currentMessage().contains("Phase plane"));
        } else {
            QCOMPARE(shown, 5);
            QVERIFY(w.charts().crowdedOut().empty());
        }
        // Every chart's plot area keeps room for a curve: at least 4 lines of its text.
        for (int c = 0; c < ChartPanel::State; ++c)
            if (w.charts().shown(ChartPanel::Chart(c))) {
                auto* view = w.charts().plot(ChartPanel::Chart(c)).widget();
                const double plotHeight = sa::test::plotArea(view).height();
                QVERIFY2(plotHeight >= 4 * w.presentation().chartTextPixels(),
                         qPrintable(QString("%1: plot %2 px high")
                                        .arg(ChartPanel::stem(ChartPanel::Chart(c)))
                                        .arg(plotHeight)));
            }
        // Leaving it brings every chart back.
        w.presentation().setPresenting(false);
        QTRY_VERIFY(!w.isFullScreen());
        for (int c = 0; c < ChartPanel::State; ++c) QVERIFY(w.charts().shown(ChartPanel::Chart(c)));
        QVERIFY(w.findChild<QAction*>("chart.phase")->isChecked());
    }

    // View → Charts swaps a chart in: the one chosen longest ago makes room, and nothing
    // is squeezed. Unticking one lets a waiting one back.
    void viewChartsSwapsWhenFull() {
        if (screenSpec != "1280x720") QSKIP("room for every chart on this screen");
        MainWindow w(false);
        present(w, paperSine());
        auto* phase = w.findChild<QAction*>("chart.phase");
        auto* torques = w.findChild<QAction*>("chart.torques");
        phase->trigger();
        QCoreApplication::processEvents();
        QVERIFY(w.charts().shown(ChartPanel::Phase));
        QVERIFY(!w.charts().shown(ChartPanel::Torques));  // Sliding came before it
        QVERIFY(phase->isChecked() && !torques->isChecked());
        w.charts().showSamples(paperSine(), 6.0, 16.0);
        QCoreApplication::processEvents();
        w.charts().flushChanges();
        const QString wrong = chartsWrong(w);
        QVERIFY2(wrong.isEmpty(), qPrintable(wrong));
        w.findChild<QAction*>("chart.errors")->trigger();  // untick: room for the torques
        QCoreApplication::processEvents();
        QVERIFY(!w.charts().shown(ChartPanel::Errors));
        QVERIFY(w.charts().shown(ChartPanel::Torques) && torques->isChecked());
    }

    // A lesson's chart (the finite-time lesson's phase plane) is among those shown, however
    // few fit; the grid stays readable.
    void aLessonShowsTheChartItPointsAt() {
        MainWindow w(false);
        present(w, paperSine());
        w.openLesson(4);
        QVERIFY(w.lessonPanel()->text().contains("phase plane"));
        QCoreApplication::processEvents();
        QVERIFY(w.charts().shown(ChartPanel::Phase));
        QVERIFY(w.findChild<QAction*>("chart.phase")->isChecked());
        w.setRunning(false);
        w.charts().showSamples(paperSine(), 6.0, 16.0);
        QCoreApplication::processEvents();
        w.charts().flushChanges();
        const QString wrong = chartsWrong(w);
        QVERIFY2(wrong.isEmpty(), qPrintable(wrong));
    }

    // Larger text in presentation mode never asks for more than the screen: a window
    // manager that cannot make it full screen (or none) would leave it wider than the
    // screen (1569 px at 1280 × 720 after Ctrl+= twice, on a real X server).
    void largerTextStillFitsTheScreen() {
        MainWindow w(false);
        present(w, paperSine());
        w.compare({ControllerKind::NftsmcT2, ControllerKind::Smc, ControllerKind::Ctc});
        QTRY_COMPARE(w.runs().size(), std::size_t(3));
        const QSize screen = w.screen()->availableGeometry().size();
        for (int i = 0; i <= 2; ++i) {
            if (i > 0) QTest::keyClick(&w, Qt::Key_Equal, Qt::ControlModifier);
            for (int k = 0; k < 5; ++k) QTest::qWait(20);  // queued fits
            const QSize min = w.minimumSizeHint().expandedTo(w.minimumSize());
            QStringList why;
            for (QWidget* c : w.findChildren<QWidget*>(Qt::FindDirectChildrenOnly))
                if (c->isVisible())
                    why << QString("%1 %2×%3")
                               .arg(c->objectName().isEmpty() ? c->metaObject()->className()
                                                              : c->objectName())
                               .arg(c->minimumSizeHint().width())
                               .arg(c->minimumSizeHint().height());
            QVERIFY2(min.width() <= screen.width() && min.height() <= screen.height(),
                     qPrintable(QString("Ctrl+= ×%1: minimum %2×%3 (%4)")
                                    .arg(i)
                                    .arg(min.width())
                                    .arg(min.height())
                                    .arg(why.join(", "))));
        }
        // At 1280 × 720 the presentation text is as large as fits: Ctrl+= says why it did
        // not grow.
        if (w.presentation().textScale() < 1.0)
            QFAIL("the text smaller than normal");
        else if (w.presentation().textScale() == 1.0)
            QVERIFY2(w.statusBar()->currentMessage().startsWith("No room for larger text"),
                     qPrintable(w.statusBar()->currentMessage()));
        w.setRunning(false);
        w.presentation().setTextScale(1.0);
    }

    // "No room for X" is said only while X has no room: leaving presentation mode (every
    // chart back) takes it away, and while it is said, X is not shown.
    void noRoomOnlyWhileTheChartIsOut() {
        MainWindow w(false);
        present(w, paperSine());
        w.resize(w.screen()->availableGeometry().size() * 0.8);  // fewer rows fit
        w.presentation().setTextScale(ui::Presentation::kTextStep);
        for (int k = 0; k < 5; ++k) QTest::qWait(20);
        const auto said = [&] { return w.statusBar()->currentMessage(); };
        for (int c = 0; c < ChartPanel::State; ++c)
            if (said().startsWith("No room for") &&
                said().contains(w.charts().plot(ChartPanel::Chart(c)).title()))
                QVERIFY2(!w.charts().shown(ChartPanel::Chart(c)), qPrintable(said()));
        w.presentation().setTextScale(1.0);
        w.presentation().setPresenting(false);
        QTRY_VERIFY(!w.isFullScreen());
        w.resize(1200, 700);
        for (int k = 0; k < 5; ++k) QTest::qWait(20);
        QTRY_VERIFY(w.charts().crowdedOut().empty());
        QVERIFY2(!said().contains("No room"), qPrintable(said()));
    }

    // The running law's gains with their units whole, at the presentation text size and
    // one step larger, with no sideways scrolling.
    void theGainsShowTheirUnits() {
        MainWindow w(false);
        present(w, paperSine());
        QCoreApplication::processEvents();  // the boxes' widths follow the new text
        QString wrong = settingsWrong(w);
        QVERIFY2(wrong.isEmpty(), qPrintable(wrong));
        QTest::keyClick(&w, Qt::Key_Equal, Qt::ControlModifier);
        QTest::qWait(50);
        wrong = settingsWrong(w);
        QVERIFY2(wrong.isEmpty(), qPrintable("one step larger: " + wrong));
    }
};

int main(int argc, char** argv) {
    std::vector<char*> args;
    screenSpec = sa::test::screenArgument(argc, argv, "1280x720", args);
    QTemporaryDir dir;
    if (!sa::test::useOffscreenScreen(screenSpec, dir)) return 2;
    int n = int(args.size());
    QApplication app(n, args.data());
    TestPresentationFit t;
    return QTest::qExec(&t, n, args.data());
}

#include "test_presentation_fit.moc"
