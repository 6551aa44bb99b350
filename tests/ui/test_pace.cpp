// The status bar's real-time factor: "paused" while paused, never negative after the runs
// are replaced from t = 0, and not an average over a pause.
#include <QLabel>
#include <QRegularExpression>
#include <QStatusBar>
#include <QTest>

#include "WindowTest.h"
#include "window/MainWindow.h"
#include "window/PaceMeter.h"

using namespace sa;
using sa::ui::MainWindow;
using sa::ui::PaceMeter;

namespace {

// The figure the label shows, NaN when it shows none.
double figure(const QString& text) {
    const QRegularExpressionMatch m = QRegularExpression("^(-?[0-9.]+)× real time$").match(text);
    return m.hasMatch() ? m.captured(1).toDouble() : std::nan("");
}

}  // namespace

class TestPace : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { test::useTestPaths(); }
    void init() { QTest::failOnWarning(QRegularExpression(".*")); }

    void meterCases() {
        PaceMeter m;
        QCOMPARE(m.text(true), QString("— real time"));
        QCOMPARE(m.text(false), QString("paused"));
        m.take(10.0, 3.0);
        QCOMPARE(m.text(true), QString("— real time"));
        m.take(10.5, 4.0);
        QCOMPARE(m.text(true), QString("2.00× real time"));
        QCOMPARE(m.text(false), QString("paused"));
        // The clock back to 0 (runs replaced): measured again from there.
        m.take(10.6, 0.0);
        QCOMPARE(m.text(true), QString("— real time"));
        m.take(11.1, 0.25);
        QCOMPARE(m.text(true), QString("0.50× real time"));
        // Over the last second only.
        m.take(12.1, 1.25);
        m.take(12.6, 1.75);
        QCOMPARE(m.text(true), QString("1.00× real time"));
    }

    void theWindowsReadout() {
        MainWindow w(false);
        w.useScenario(test::quickScenario());
        auto* pace = w.statusBar()->findChild<QLabel*>("statusPace");
        QVERIFY(pace);
        test::runTo(w, 0.3);
        w.refreshFrame();
        QCOMPARE(pace->text(), QString("paused"));
        // Running at 1×, then every law from t = 0 in place of the run: the clock goes back.
        w.setSpeed(1.0);
        w.setStopTime(30.0);
        w.setRunning(true);
        QTest::qWait(700);
        w.compare({ControllerKind::Nftsmc, ControllerKind::Smc});
        QTRY_COMPARE(w.runs().size(), std::size_t(2));
        for (int i = 0; i < 6; ++i) {
            QTest::qWait(150);
            w.refreshFrame();
            const double rtf = figure(pace->text());
            QVERIFY2(pace->text() == "— real time" || (rtf >= 0.0 && rtf < 3.0),
                     qPrintable(pace->text()));
        }
        w.setRunning(false);
        w.refreshFrame();
        QCOMPARE(pace->text(), QString("paused"));
    }
};

QTEST_MAIN(TestPace)
#include "test_pace.moc"
