// The marks of settings changes: what they say and when, and that a chart shows them on hover.
#include <QDir>
#include <QSlider>
#include <QStandardPaths>
#include <QTest>

#include "WindowTest.h"
#include "plot/ChartPanel.h"
#include "runs/ChangeMarks.h"
#include "settings/ControlPanel.h"
#include "window/MainWindow.h"

using namespace sa;
using sa::ui::ChangeMarks;
using sa::ui::MainWindow;

namespace {

// Every text a tooltip shows along the middle row of a chart's widget.
QStringList hoverTexts(ui::Plot& plot) {
    QStringList texts;
    QWidget* w = plot.widget();
    for (int x = 0; x < w->width(); ++x) {
        const QString t = plot.toolTipAt(QPoint(x, w->height() / 2));
        if (!t.isEmpty() && !texts.contains(t)) texts << t;
    }
    return texts;
}

}  // namespace

class TestChangeMarks : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { test::useTestPaths(); }

    void aChangeThatActsIsMarkedWhereItActs() {
        const Scenario s;
        ChangeMarks m;
        m.restart(s);
        Scenario next = s;
        next.control.reaching.k01 = 10.0;
        m.take(1.0, next);
        QCOMPARE(m.marks().size(), std::size_t(1));
        QCOMPARE(m.marks()[0].t, 1.0);
        QCOMPARE(m.marks()[0].what, QString("k₀₁ = 10 1/s² or 1/s"));
        // The same settings again, or one that waits for a reset: no mark.
        m.take(2.0, next);
        next.loop.rate = 250.0;
        next.initial.q1 = 0.2;
        m.take(3.0, next);
        QCOMPARE(m.marks().size(), std::size_t(1));
        QCOMPARE(m.live().loop.rate, s.loop.rate);
        // A reset starts without marks, with everything applied.
        m.restart(next);
        QVERIFY(m.marks().empty());
        QCOMPARE(m.live().loop.rate, 250.0);
    }

    void aDragIsOneMarkFromWhereItStarted() {
        const Scenario s;
        ChangeMarks m;
        m.restart(s);
        Scenario next = s;
        for (int i = 1; i <= 20; ++i) {  // a slider dragged over 0.2 s of sim time
            next.control.reaching.k01 = s.control.reaching.k01 + i;
            m.take(4.0 + 0.01 * i, next);
        }
        QCOMPARE(m.marks().size(), std::size_t(1));
        QCOMPARE(m.marks()[0].t, 4.01);
        QCOMPARE(m.marks()[0].what,
                 QString("k₀₁ = %1 1/s² or 1/s").arg(s.control.reaching.k01 + 20));
        // Dragged back where it started within the join: no mark is left.
        m.take(4.3, s);
        QVERIFY(m.marks().empty());
        // Later than the join, a change is a mark of its own.
        m.take(5.0, next);
        m.take(6.0, s);
        QCOMPARE(m.marks().size(), std::size_t(2));
        QCOMPARE(m.marks()[1].t, 6.0);
    }

    // A drag that goes on longer than the join (a lecturer's slow drag, 2 s of sim time at
    // 1×) is still one mark: the join counts from the drag's last change, not its first.
    void aLongDragIsOneMark() {
        const Scenario s;
        ChangeMarks m;
        m.restart(s);
        Scenario next = s;
        for (int i = 1; i <= 100; ++i) {
            next.control.reaching.k01 = s.control.reaching.k01 + 0.1 * i;
            m.take(1.0 + 0.02 * i, next);
        }
        QCOMPARE(m.marks().size(), std::size_t(1));
        QCOMPARE(m.marks()[0].t, 1.02);
        QCOMPARE(m.marks()[0].what,
                 QString("k₀₁ = %1 1/s² or 1/s").arg(s.control.reaching.k01 + 10.0));
        // A change more than kJoinSeconds after the drag's last one is a mark of its own.
        next.control.reaching.k02 = 1.0;
        m.take(3.01 + ChangeMarks::kJoinSeconds, next);
        QCOMPARE(m.marks().size(), std::size_t(2));
    }

    void theChartsShowTheMarkOnHover() {
        QTest::failOnWarning(QRegularExpression(".*"));
        MainWindow w(false);
        w.useScenario(test::quickScenario());
        w.resize(1280, 720);
        QTest::ignoreMessage(QtWarningMsg, "This plugin does not support propagateSizeHints()");
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        test::runTo(w, 0.5);
        const double at = w.simTime();
        auto* slider = w.controls().findChild<QSlider*>("reaching.k01/slider");
        QVERIFY(slider);
        slider->setValue(slider->value() + 200);
        const double k01 = w.controls().scenario().control.reaching.k01;
        QTRY_VERIFY(w.appliedGeneration() >= w.lastPosted());
        test::runTo(w, 1.5);
        w.setTimeWindow(2.0);
        w.refreshFrame();
        w.charts().flushChanges();

        // In the table's symbol and unit, to four significant digits.
        const QString expected = QString("t = %1 s: k₀₁ = %2 1/s² or 1/s")
                                     .arg(at, 0, 'f', 3)
                                     .arg(QString::number(k01, 'g', 4));
        const QStringList errors = hoverTexts(w.charts().plot(ui::ChartPanel::Errors));
        QVERIFY2(errors == QStringList{expected},
                 qPrintable(errors.join(" | ") + " vs " + expected));
        QCOMPARE(hoverTexts(w.charts().plot(ui::ChartPanel::Torques)), QStringList{expected});
        QVERIFY(hoverTexts(w.charts().plot(ui::ChartPanel::Phase)).isEmpty());
        // A reset starts again without marks.
        w.reset();
        QTRY_COMPARE(w.simTime(), 0.0);
        w.refreshFrame();
        w.charts().flushChanges();
        QVERIFY(hoverTexts(w.charts().plot(ui::ChartPanel::Errors)).isEmpty());
    }
};

QTEST_MAIN(TestChangeMarks)
#include "test_change_marks.moc"
