// The window on a small screen and on a scaled one, offscreen: it opens inside the
// available area, its minimum fits there, and at 1280 × 720 no panel is clipped and
// no chart label elided. The screen comes from the offscreen platform's config file:
// the argument "1280x720" (default) or "1920x1080@1.5" (QT_SCALE_FACTOR 1.5, the
// same 1280 × 720 logical pixels).
#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QGraphicsTextItem>
#include <QGraphicsView>
#include <QLabel>
#include <QScreen>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <cstring>
#include <vector>

#include "AxisLabels.h"
#include "OffscreenScreen.h"
#include "WindowTest.h"
#include "io/ScenarioIo.h"
#include "plot/ChartPanel.h"
#include "runs/Timeline.h"
#include "sim/Simulation.h"
#include "views/ArmView.h"
#include "views/FuzzyView.h"
#include "window/MainWindow.h"
#include "window/Presentation.h"
#include "window/ScreenFit.h"

using namespace sa;
using sa::ui::MainWindow;

namespace {

// Every chart, dock and view lies inside the window and has at least its minimum size.
QString clipped(MainWindow& w) {
    QStringList out;
    std::vector<QWidget*> panels{&w.charts(), w.findChild<ui::ArmView*>(),
                                 w.findChild<ui::FuzzyView*>()};
    for (int c = 0; c < ui::ChartPanel::ChartCount; ++c)
        if (!w.charts().plot(ui::ChartPanel::Chart(c)).widget()->isHidden())
            panels.push_back(w.charts().plot(ui::ChartPanel::Chart(c)).widget());
    for (QDockWidget* d : w.findChildren<QDockWidget*>()) panels.push_back(d);
    for (QWidget* p : panels) {
        if (!p || !p->isVisible()) continue;
        // A dock behind another's tab is moved out of sight on purpose.
        QWidget* dock = p;
        while (dock && !qobject_cast<QDockWidget*>(dock)) dock = dock->parentWidget();
        if (dock && !w.tabifiedDockWidgets(static_cast<QDockWidget*>(dock)).isEmpty() &&
            dock->visibleRegion().isEmpty())
            continue;
        const QRect r(p->mapTo(&w, QPoint(0, 0)), p->size());
        const QString name =
            p->objectName().isEmpty() ? p->metaObject()->className() : p->objectName();
        if (!w.rect().contains(r))
            out << QString("%1 at %2,%3 %4×%5 leaves the window")
                       .arg(name)
                       .arg(r.x())
                       .arg(r.y())
                       .arg(r.width())
                       .arg(r.height());
        if (p->width() < p->minimumSizeHint().width() ||
            p->height() < p->minimumSizeHint().height() || p->width() < p->minimumWidth() ||
            p->height() < p->minimumHeight())
            out << QString("%1 squeezed to %2×%3").arg(name).arg(p->width()).arg(p->height());
    }
    return out.join("; ");
}

}  // namespace

class TestWindowFit : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        QTest::failOnWarning(QRegularExpression(".*"));
    }

    void openingGeometryCases() {
        const QRect hd(0, 0, 1920, 1080), small(0, 0, 1280, 720);
        // Room enough: the preferred size, centred.
        QCOMPARE(ui::openingGeometry(hd, {1600, 960}, {1000, 600}), QRect(160, 60, 1600, 960));
        // 92 % of 1280 × 720 = 1177 × 662, centred: (51, 29).
        QCOMPARE(ui::openingGeometry(small, {1600, 960}, {1000, 600}), QRect(51, 29, 1177, 662));
        // Never below the minimum, the top left corner kept on the screen.
        QCOMPARE(ui::openingGeometry(small, {1600, 960}, {1300, 700}), QRect(0, 10, 1300, 700));
        // An available area below a top panel.
        QCOMPARE(ui::openingGeometry(QRect(0, 32, 1280, 688), {800, 600}, {400, 300}),
                 QRect(240, 76, 800, 600));
    }

    void opensInsideTheAvailableArea() {
        MainWindow w(false);
        // The offscreen platform says so for any top-level window; nothing else may warn.
        QTest::ignoreMessage(QtWarningMsg, "This plugin does not support propagateSizeHints()");
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        const QRect avail = w.screen()->availableGeometry();
        QCOMPARE(avail.size(), QSize(1280, 720));  // logical pixels, scaled or not
        const QSize min = w.minimumSizeHint().expandedTo(w.minimumSize());
        QVERIFY2(min.width() <= avail.width() && min.height() <= avail.height(),
                 qPrintable(QString("minimum %1×%2").arg(min.width()).arg(min.height())));
        QVERIFY2(avail.contains(w.frameGeometry()),
                 qPrintable(QString("frame %1,%2 %3×%4")
                                .arg(w.frameGeometry().x())
                                .arg(w.frameGeometry().y())
                                .arg(w.frameGeometry().width())
                                .arg(w.frameGeometry().height())));
        // Little room: the fuzzy model and the Runs table sit in tabs beside the settings.
        auto* fuzzy = w.findChild<QDockWidget*>("fuzzyDock");
        auto* settings = w.findChild<QDockWidget*>("settingsDock");
        auto* runs = w.findChild<QDockWidget*>("runsDock");
        QVERIFY(fuzzy && settings && runs);
        const QList<QDockWidget*> tabs = w.tabifiedDockWidgets(fuzzy);
        QCOMPARE(tabs.size(), 2);
        QVERIFY(tabs.contains(settings) && tabs.contains(runs));
    }

    // A lesson's paragraph does not push the window past a small screen: there it is a tab
    // over the settings (beside the charts it made the window wider than 1280 px).
    void aLessonStillFits() {
        MainWindow w(false);
        QTest::ignoreMessage(QtWarningMsg, "This plugin does not support propagateSizeHints()");
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        w.openLesson(0);
        QTRY_COMPARE(w.runs().size(), std::size_t(2));
        QCoreApplication::processEvents();
        const QRect avail = w.screen()->availableGeometry();
        const QSize min = w.minimumSizeHint().expandedTo(w.minimumSize());
        QVERIFY2(min.width() <= avail.width() && min.height() <= avail.height(),
                 qPrintable(QString("minimum %1×%2").arg(min.width()).arg(min.height())));
        QVERIFY(avail.contains(w.frameGeometry()));
        auto* lesson = w.findChild<QDockWidget*>("lessonDock");
        QVERIFY(lesson && lesson->isVisible());
        QVERIFY(w.tabifiedDockWidgets(lesson).contains(w.findChild<QDockWidget*>("settingsDock")));
        w.setRunning(false);
    }

    // With several runs each chart's title is drawn whole (Qt Charts elides a title that
    // does not fit: the text drawn then differs from the title set).
    void chartTitlesWholeWithSeveralRuns() {
        MainWindow w(false);
        QTest::ignoreMessage(QtWarningMsg, "This plugin does not support propagateSizeHints()");
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        w.resize(1280, 720);
        w.compare({ControllerKind::Nftsmc, ControllerKind::Smc});
        QTRY_COMPARE(w.runs().size(), std::size_t(2));
        QTest::qWait(300);  // a few frames: the overlay's titles are set
        for (int c = 0; c < ui::ChartPanel::ChartCount; ++c) {
            ui::Plot& plot = w.charts().plot(ui::ChartPanel::Chart(c));
            if (plot.widget()->isHidden()) continue;
            auto* view = qobject_cast<QGraphicsView*>(plot.widget());
            QVERIFY(view && view->scene());
            QString drawn;  // the text item that starts as the title does
            for (QGraphicsItem* item : view->scene()->items())
                if (auto* text = dynamic_cast<QGraphicsTextItem*>(item);
                    text && text->isVisible() &&
                    text->toPlainText().startsWith(plot.title().left(6)))
                    drawn = text->toPlainText();
            QVERIFY2(drawn == plot.title(),
                     qPrintable(QString("%1: title '%2' drawn as '%3'")
                                    .arg(ui::ChartPanel::stem(ui::ChartPanel::Chart(c)),
                                         plot.title(), drawn)));
        }
    }

    // Nothing a lecturer does pushes the window off its screen: scrubbing the timeline of
    // four runs (each a line of values under it, long ones too), back to Live, and the
    // text two steps larger.
    void staysOnTheScreen() {
        MainWindow w(false);
        QTest::ignoreMessage(QtWarningMsg, "This plugin does not support propagateSizeHints()");
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        const QRect avail = w.screen()->availableGeometry();
        const auto inside = [&](const char* when) {
            for (int i = 0; i < 5; ++i) QTest::qWait(20);  // queued layouts and fits
            const QRect f = w.frameGeometry();
            return avail.contains(f) ? QString()
                                     : QString("%1: frame %2,%3 %4×%5 leaves %6×%7")
                                           .arg(when)
                                           .arg(f.x())
                                           .arg(f.y())
                                           .arg(f.width())
                                           .arg(f.height())
                                           .arg(avail.width())
                                           .arg(avail.height());
        };
        w.useScenario(sa::test::quickScenario());
        w.compare({ControllerKind::Nftsmc, ControllerKind::Smc, ControllerKind::Ctc,
                   ControllerKind::Nftsmc});
        QTRY_COMPARE(w.runs().size(), std::size_t(4));
        sa::test::runTo(w, 0.5);
        // Its bottom on the screen's: the readout's lines must not push it below.
        w.move(w.frameGeometry().x(), avail.bottom() + 1 - w.frameGeometry().height());
        QString bad = inside("moved down");
        const QSize live = w.size();
        QVERIFY2(bad.isEmpty(), qPrintable(bad));
        for (const double t : {0.1, 0.25, 0.4}) {
            w.setCursorTime(t);
            w.refreshFrame();
            bad = inside("scrubbed");
            QVERIFY2(bad.isEmpty(), qPrintable(bad));
        }
        // A readout longer than any screen is wide.
        w.timeline().setValues(
            {{Qt::red, "a run with a long name", QString("q = (1.0000, 2.0000) ").repeated(20)},
             {Qt::blue, "another", QString("e = (0.0001, 0.0002) ").repeated(20)}});
        bad = inside("a long readout");
        QVERIFY2(bad.isEmpty(), qPrintable(bad));
        w.clearCursor();
        bad = inside("live");
        QVERIFY2(bad.isEmpty(), qPrintable(bad));
        // Live again, the window is as it was before the readout made it grow (it stayed
        // 11 px taller offscreen, 49 px on an X server).
        QTRY_COMPARE(w.size(), live);
        for (int i = 0; i < 2; ++i) {
            QTest::keyClick(&w, Qt::Key_Equal, Qt::ControlModifier);
            bad = inside("Ctrl+=");
            QVERIFY2(bad.isEmpty(), qPrintable(bad));
        }
        w.setCursorTime(0.3);
        bad = inside("scrubbed at the larger text");
        QVERIFY2(bad.isEmpty(), qPrintable(bad));
        // A window that hangs off the screen comes back inside it with the next text size.
        w.setGeometry(120, 80, 1200, 700);
        QVERIFY(!avail.contains(w.frameGeometry()));
        QTest::keyClick(&w, Qt::Key_Minus, Qt::ControlModifier);
        bad = inside("Ctrl+-");
        QVERIFY2(bad.isEmpty(), qPrintable(bad));
        w.presentation().setTextScale(1.0);
    }

    // A message in the status bar has its own room, left of the time and RMS readouts: it is
    // never drawn under them, and cut (with "…") only after its first words.
    void messagesBesideTheReadout() {
        MainWindow w(false);
        QTest::ignoreMessage(QtWarningMsg, "This plugin does not support propagateSizeHints()");
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        w.useScenario(sa::test::quickScenario());
        sa::test::runTo(w, 0.5);
        w.refreshFrame();
        const QString m =
            "No room for Phase plane at this text size: View → Charts shows it in "
            "place of the chart chosen longest ago";
        for (const QString& said : {m, QString("Clip written: /tmp/a/long/folder/lecture-clip.mp4 "
                                               "(240 frames, 8 s) and its record "
                                               "/tmp/a/long/folder/lecture-clip.json")}) {
            w.statusBar()->showMessage(said);
            QCoreApplication::processEvents();
            auto* label = w.statusBar()->findChild<QLabel*>("statusMessage");
            QVERIFY(label && label->isVisible());
            const QString shown = label->text();
            QVERIFY2(shown == said || (shown.endsWith(u'…') && said.startsWith(shown.chopped(1)) &&
                                       shown.size() >= 24),
                     qPrintable(shown));
            QVERIFY(label->fontMetrics().horizontalAdvance(shown) <= label->contentsRect().width());
            const QRect at(label->mapTo(&w, QPoint(0, 0)), label->size());
            for (const char* name : {"statusTime", "statusPace", "statusRms"}) {
                auto* readout = w.statusBar()->findChild<QLabel*>(name);
                QVERIFY2(readout && readout->isVisible() && !readout->text().isEmpty(), name);
                const QRect r(readout->mapTo(&w, QPoint(0, 0)), readout->size());
                QVERIFY2(!at.intersects(r), name);
                QVERIFY2(w.rect().contains(r), name);
            }
        }
    }

    // "No room for X" holds only while X has no room: the message goes when X is back.
    void noRoomOnlyWhileThereIsNone() {
        MainWindow w(false);
        QTest::ignoreMessage(QtWarningMsg, "This plugin does not support propagateSizeHints()");
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        for (int i = 0; i < 8 && w.charts().crowdedOut().empty(); ++i) {
            QTest::keyClick(&w, Qt::Key_Equal, Qt::ControlModifier);
            QTest::qWait(50);
        }
        QVERIFY(!w.charts().crowdedOut().empty());
        QVERIFY2(w.statusBar()->currentMessage().startsWith("No room for"),
                 qPrintable(w.statusBar()->currentMessage()));
        QTest::keyClick(&w, Qt::Key_0, Qt::ControlModifier);
        QTRY_VERIFY(w.charts().crowdedOut().empty());
        QTest::qWait(50);
        QVERIFY2(!w.statusBar()->currentMessage().contains("No room"),
                 qPrintable(w.statusBar()->currentMessage()));
        // A message said since stays when the charts come back.
        for (int i = 0; i < 8 && w.charts().crowdedOut().empty(); ++i) {
            QTest::keyClick(&w, Qt::Key_Equal, Qt::ControlModifier);
            QTest::qWait(50);
        }
        QVERIFY(!w.charts().crowdedOut().empty());
        w.statusBar()->showMessage("Branched smc at t = 0.3 s");
        QTest::keyClick(&w, Qt::Key_0, Qt::ControlModifier);
        QTRY_VERIFY(w.charts().crowdedOut().empty());
        QTest::qWait(50);
        QCOMPARE(w.statusBar()->currentMessage(), QString("Branched smc at t = 0.3 s"));
    }

    void nothingClippedAtTheWholeScreen() {
        MainWindow w(false);
        // The offscreen platform says so for any top-level window; nothing else may warn.
        QTest::ignoreMessage(QtWarningMsg, "This plugin does not support propagateSizeHints()");
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        sa::Simulation sim(sa::io::loadScenario(":paper-sine").scenario);
        for (int i = 0; i < 16000; ++i) sim.step();
        const std::vector<Sample>& s = sim.recorder().samples();
        for (QSize size : {QSize(1280, 720), w.minimumSizeHint()}) {
            w.resize(size);
            QCoreApplication::processEvents();
            // The start (errors of tenths) and later (errors of hundredths: longer labels).
            for (const double from : {0.0, 6.0}) {
                w.charts().showSamples(s, from, from + 10.0);
                QCoreApplication::processEvents();
                const QString wrong = clipped(w);
                QVERIFY2(wrong.isEmpty(), qPrintable(wrong));
                for (int c = 0; c < ui::ChartPanel::ChartCount; ++c) {
                    if (w.charts().plot(ui::ChartPanel::Chart(c)).widget()->isHidden()) continue;
                    const auto l =
                        sa::test::axisLabels(w.charts().plot(ui::ChartPanel::Chart(c)).widget());
                    for (const QStringList& axis : {l.x, l.y}) {
                        const QString bad = sa::test::checkTicks(axis);
                        QVERIFY2(bad.isEmpty(),
                                 qPrintable(QString("%1 at %2×%3: %4")
                                                .arg(ui::ChartPanel::stem(ui::ChartPanel::Chart(c)))
                                                .arg(w.width())
                                                .arg(w.height())
                                                .arg(bad)));
                    }
                }
            }
        }
    }
};

int main(int argc, char** argv) {
    // The screen: WxH[@scale], from the first argument (QTest takes the rest).
    std::vector<char*> args;
    const QByteArray spec = sa::test::screenArgument(argc, argv, "1280x720", args);
    QTemporaryDir dir;
    if (!sa::test::useOffscreenScreen(spec, dir)) return 2;
    int n = int(args.size());
    QApplication app(n, args.data());
    TestWindowFit t;
    return QTest::qExec(&t, n, args.data());
}

#include "test_window_fit.moc"
