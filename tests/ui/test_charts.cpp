// The chart grid as a frame leaves it: the curves are the decimation of the
// window's samples against each chart's plot width, spikes survive, and the axes
// hold every plotted point without wasting the chart's height.
#include <QTest>
#include <algorithm>
#include <cmath>
#include <vector>

#include "plot/ChartPanel.h"
#include "plot/Decimate.h"

using sa::Sample;
using sa::ui::ChartPanel;

namespace {

// 60 s at 1 kHz with chattering torques and one single-sample spike of S₂.
std::vector<Sample> run() {
    std::vector<Sample> s(60'000);
    for (std::size_t i = 0; i < s.size(); ++i) {
        Sample& x = s[i];
        x.t = i * 1e-3;
        x.q[0] = std::sin(x.t), x.qd[0] = std::sin(x.t + 0.01);
        x.q[1] = 0.5 * std::cos(x.t), x.qd[1] = 0.5 * std::cos(x.t + 0.01);
        x.e[0] = x.q[0] - x.qd[0], x.e[1] = x.q[1] - x.qd[1];
        x.tau[0] = 10.0 * std::sin(3.0 * x.t) + ((i % 3 == 0) ? 2.0 : -2.0);
        x.tau[1] = 5.0 * std::cos(2.0 * x.t);
        x.s[0] = 1e-3 * std::sin(7.0 * x.t), x.s[1] = (i == 41'234) ? 0.5 : 1e-3 * x.t;
        x.de[0] = std::cos(x.t), x.de[1] = -std::sin(x.t);
    }
    return s;
}

}  // namespace

class TestCharts : public QObject {
    Q_OBJECT
  private slots:
    void init() { QTest::failOnWarning(QRegularExpression(".*")); }

    void aFrameShowsTheDecimatedWindow() {
        ChartPanel panel;
        panel.resize(1100, 800);
        // The offscreen platform says so for any top-level window; nothing else may warn.
        QTest::ignoreMessage(QtWarningMsg, "This plugin does not support propagateSizeHints()");
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        const std::vector<Sample> s = run();
        const double t0 = 0.0, t1 = 60.0;  // a full 60 s window
        panel.showSamples(s, t0, t1);
        QCoreApplication::processEvents();
        panel.showSamples(s, t0, t1);  // after the first layout, as every live frame

        using Value = double (*)(const Sample&);
        const struct {
            ChartPanel::Chart chart;
            std::vector<Value> values;
        } charts[] = {
            {ChartPanel::Positions,
             {[](const Sample& x) { return x.q[0]; }, [](const Sample& x) { return x.qd[0]; },
              [](const Sample& x) { return x.q[1]; }, [](const Sample& x) { return x.qd[1]; }}},
            {ChartPanel::Errors,
             {[](const Sample& x) { return x.e[0]; }, [](const Sample& x) { return x.e[1]; }}},
            {ChartPanel::Torques,
             {[](const Sample& x) { return x.tau[0]; }, [](const Sample& x) { return x.tau[1]; }}},
            {ChartPanel::Sliding,
             {[](const Sample& x) { return x.s[0]; }, [](const Sample& x) { return x.s[1]; }}},
        };
        int smallColumns = 1 << 30;
        for (ChartPanel::Chart c : {ChartPanel::Errors, ChartPanel::Torques, ChartPanel::Sliding})
            smallColumns = std::min(smallColumns, std::max(100, panel.plot(c).plotWidth() / 2));
        for (const auto& c : charts) {
            const sa::ui::Plot& p = panel.plot(c.chart);
            const int width = p.plotWidth();
            QVERIFY2(width > 100 && width < 1100, qPrintable(p.title()));
            const sa::ui::AxisRanges r = p.ranges();
            QCOMPARE(r.x0, t0);
            QCOMPARE(r.x1, t1);
            double lo = 1e300, hi = -1e300;
            // The data's curves; the S chart's next series is the ±φ band (test_window).
            // The timeline's cursor and the other runs' curves follow, empty for one run
            // without a cursor.
            const int own = int(c.values.size()) + (c.chart == ChartPanel::Sliding ? 1 : 0);
            QCOMPARE(p.seriesCount(), own + 1 + 2 * ChartPanel::kMaxRuns);
            for (int i = own; i < p.seriesCount(); ++i) QCOMPARE(p.pointCount(i), qsizetype(0));
            for (int i = 0; i < int(c.values.size()); ++i) {
                const QList<QPointF> shown = p.points(i);
                // About one point per pixel of the plot area: a min/max pair per 2-px column.
                QVERIFY2(shown.size() <= 2 * (std::max(100, width / 2) + 1),
                         qPrintable(QString("%1: %2 points over %3 px")
                                        .arg(p.title())
                                        .arg(shown.size())
                                        .arg(width)));
                // Exactly the min/max decimation with the chart's column count; the small
                // charts share the narrowest one's (one pass over the samples for all six).
                QCOMPARE(shown, sa::ui::decimateMinMax(s, c.values[i], t0, t1,
                                                       c.chart == ChartPanel::Positions
                                                           ? std::max(100, width / 2)
                                                           : smallColumns));
                for (const Sample& x : s) {
                    lo = std::min(lo, c.values[i](x));
                    hi = std::max(hi, c.values[i](x));
                }
            }
            // Every sample's value is inside the y range, and the range is not more than
            // 1.65 times the data's span (5 % padding, ends rounded out to half steps).
            QVERIFY2(r.y0 <= lo && hi <= r.y1, qPrintable(p.title()));
            QVERIFY2(r.y1 - r.y0 <= 1.65 * (hi - lo),
                     qPrintable(QString("%1: [%2, %3] for data in [%4, %5]")
                                    .arg(p.title())
                                    .arg(r.y0)
                                    .arg(r.y1)
                                    .arg(lo)
                                    .arg(hi)));
        }
        // The one-sample spike of S₂ is on the chart.
        const QList<QPointF> s2 = panel.plot(ChartPanel::Sliding).points(1);
        QVERIFY(std::any_of(s2.begin(), s2.end(), [](const QPointF& p) { return p.y() == 0.5; }));
        // The phase plane: axes around every plotted point.
        const sa::ui::Plot& ph = panel.plot(ChartPanel::Phase);
        const sa::ui::AxisRanges r = ph.ranges();
        for (int i = 0; i < ph.seriesCount(); ++i)
            for (const QPointF& p : ph.points(i))
                QVERIFY(r.x0 <= p.x() && p.x() <= r.x1 && r.y0 <= p.y() && p.y() <= r.y1);
    }

    void sameSamplesSameFrame() {
        // A paused run redraws the same picture: curves and axes unchanged.
        ChartPanel panel;
        panel.resize(900, 700);
        // The offscreen platform says so for any top-level window; nothing else may warn.
        QTest::ignoreMessage(QtWarningMsg, "This plugin does not support propagateSizeHints()");
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        std::vector<Sample> s = run();
        s.resize(12'345);
        panel.showSamples(s, 2.345, 12.345);
        QCoreApplication::processEvents();
        panel.showSamples(s, 2.345, 12.345);
        const sa::ui::AxisRanges a = panel.plot(ChartPanel::Torques).ranges();
        const QList<QPointF> curve = panel.plot(ChartPanel::Torques).points(0);
        panel.showSamples(s, 2.345, 12.345);
        const sa::ui::AxisRanges b = panel.plot(ChartPanel::Torques).ranges();
        QCOMPARE(panel.plot(ChartPanel::Torques).points(0), curve);
        QCOMPARE(b.x0, a.x0);
        QCOMPARE(b.x1, a.x1);
        QCOMPARE(b.y0, a.y0);
        QCOMPARE(b.y1, a.y1);
        // Cleared charts are empty.
        panel.clear();
        QCOMPARE(panel.totalPoints(), 0);
    }

    void theGuidesShowOverSeveralRuns() {
        // Over an overlay too, the S chart outlines the selected law's band ±φ within its
        // axes, and the phase plane draws that law's surface S = 0.
        ChartPanel panel;
        panel.resize(1100, 800);
        QTest::ignoreMessage(QtWarningMsg, "This plugin does not support propagateSizeHints()");
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        sa::ControlParams law;
        law.controller.kind = sa::ControllerKind::Nftsmc;
        law.controller.switching = sa::SwitchingKind::Saturation;
        law.controller.boundaryLayer = 0.1;  // beyond the curves' |S|
        panel.setLaw(law);
        std::vector<Sample> s = run();
        s.resize(5'000);
        const sa::ui::RunCurves runs[] = {{s, Qt::blue, "a"}, {s, Qt::darkGreen, "b"}};
        panel.showRuns(runs, 0.0, 5.0);
        QVERIFY(panel.overlays());
        const sa::ui::Plot& sliding = panel.plot(ChartPanel::Sliding);
        const QList<QPointF> band = sliding.points(2);
        QVERIFY(!band.isEmpty());
        const auto [lo, hi] = std::minmax_element(
            band.begin(), band.end(), [](QPointF a, QPointF b) { return a.y() < b.y(); });
        QCOMPARE(lo->y(), -0.1);
        QCOMPARE(hi->y(), 0.1);
        QVERIFY(sliding.ranges().y0 <= -0.1 && sliding.ranges().y1 >= 0.1);
        // Filled and edged in the selected run's colour (the last, drawn on top), the fill
        // opaque enough to see over several runs' curves, the edges opaque.
        const sa::ui::PlotBand filled = sliding.band();
        QCOMPARE(filled.y0, -0.1);
        QCOMPARE(filled.y1, 0.1);
        QVERIFY(filled.fill.isValid());
        QCOMPARE(filled.fill.rgb(), QColor(Qt::darkGreen).rgb());
        QVERIFY2(filled.fill.alphaF() >= 0.2, qPrintable(QString::number(filled.fill.alphaF())));
        QCOMPARE(sliding.seriesColour(2), QColor(Qt::darkGreen));
        const sa::ui::Plot& phase = panel.plot(ChartPanel::Phase);
        QVERIFY(phase.points(2).size() > 10);
        const sa::ui::AxisRanges r = phase.ranges();
        for (const QPointF& p : phase.points(2))
            QVERIFY(r.x0 <= p.x() && p.x() <= r.x1 && r.y0 <= p.y() && p.y() <= r.y1);
    }

    // One run: the band in the guides' grey, as opaque; with the sign function, which has
    // no boundary layer, no band at all; the axis holds ±φ beyond the curves.
    void theBandOfOneRunAndOfTheSignFunction() {
        ChartPanel panel;
        panel.resize(1100, 800);
        sa::ControlParams law;
        law.controller.kind = sa::ControllerKind::Nftsmc;
        law.controller.switching = sa::SwitchingKind::Saturation;
        law.controller.boundaryLayer = 0.5;
        panel.setLaw(law);
        std::vector<Sample> s = run();
        s.resize(5'000);
        const sa::ui::RunCurves one[] = {{s, QColor(), QString()}};
        panel.showRuns(one, 0.0, 5.0);
        const sa::ui::Plot& sliding = panel.plot(ChartPanel::Sliding);
        QVERIFY(sliding.ranges().y0 <= -0.5 && sliding.ranges().y1 >= 0.5);
        QCOMPARE(sliding.band().y1, 0.5);
        QVERIFY(sliding.band().fill.isValid());
        QVERIFY(sliding.band().fill.alphaF() >= 0.2);
        QCOMPARE(sliding.seriesColour(2).alphaF(), 1.0);
        law.controller.switching = sa::SwitchingKind::Sign;
        panel.setLaw(law);
        panel.showRuns(one, 0.0, 5.0);
        QVERIFY(!sliding.band().fill.isValid());
        QVERIFY(sliding.points(2).isEmpty());
    }
};

QTEST_MAIN(TestCharts)
#include "test_charts.moc"
