// The charts' tick labels as a reader sees them: nice numbers, zero printed "0",
// none elided, at any chart size down to the smallest and for the default scenario.
#include <QChart>
#include <QChartView>
#include <QFontMetricsF>
#include <QGraphicsTextItem>
#include <QLegendMarker>
#include <QTest>
#include <cmath>
#include <vector>

#include "AxisLabels.h"
#include "io/ScenarioIo.h"
#include "plot/ChartPanel.h"
#include "sim/Simulation.h"

using sa::Sample;
using sa::ui::ChartPanel;

namespace {

// 10 s at 1 kHz: every curve a sine of amplitude a (the phase plane ±a by ±5a).
std::vector<Sample> sines(double a) {
    std::vector<Sample> s(10'000);
    for (std::size_t i = 0; i < s.size(); ++i) {
        Sample& x = s[i];
        x.t = i * 1e-3;
        const double u = std::sin(2.0 * x.t), v = std::cos(3.0 * x.t);
        x.q[0] = x.qd[0] = a * u, x.q[1] = x.qd[1] = a * v;
        x.e[0] = a * u, x.e[1] = a * v;
        x.tau[0] = a * u, x.tau[1] = a * v;
        x.s[0] = a * u, x.s[1] = a * v;
        x.de[0] = 5 * a * v, x.de[1] = -5 * a * u;
    }
    return s;
}

// Every axis of every chart of the panel; a failure names chart, axis and labels.
void verifyAllAxes(ChartPanel& panel, const QString& what) {
    QStringList wrong;
    for (int c = 0; c < ChartPanel::ChartCount; ++c) {
        if (panel.plot(ChartPanel::Chart(c)).widget()->isHidden())
            continue;  // State, stateless law
        const sa::test::AxisLabels l =
            sa::test::axisLabels(panel.plot(ChartPanel::Chart(c)).widget());
        for (const auto& [axis, labels] : {std::pair{"x", l.x}, std::pair{"y", l.y}}) {
            const QString w = sa::test::checkTicks(labels);
            if (!w.isEmpty())
                wrong << QString("%1 chart, %2 axis: %3")
                             .arg(ChartPanel::stem(ChartPanel::Chart(c)), axis, w);
        }
    }
    QVERIFY2(wrong.isEmpty(), qPrintable(what + ":\n  " + wrong.join("\n  ")));
}

// The offscreen platform says so for any top-level window; nothing else may warn.
void showPanel(ChartPanel& panel) {
    QTest::ignoreMessage(QtWarningMsg, "This plugin does not support propagateSizeHints()");
    panel.setAttribute(Qt::WA_DontShowOnScreen);
    panel.show();
}

// Four laws' runs of the same sines, for the legend tests below.
const QStringList kFourLaws{"nftsmc-t2", "smc", "fsmc", "ctc"};
std::vector<sa::ui::RunCurves> fourRuns() {
    static const std::vector<Sample> s = sines(0.05);  // the runs' spans outlive the call
    std::vector<sa::ui::RunCurves> runs;
    for (int k = 0; k < kFourLaws.size(); ++k)
        runs.push_back({s, QColor::fromHsv(60 * k, 200, 180), kFourLaws[k]});
    return runs;
}

// The panel at this text size with the positions chart at this size, showing them.
QWidget* showFourRuns(ChartPanel& panel, double text, QSize size) {
    panel.setStyle(text, 2.5);
    showPanel(panel);
    QWidget* view = panel.plot(ChartPanel::Positions).widget();
    view->setFixedSize(size);
    panel.resize(800, 1200);
    QCoreApplication::processEvents();
    panel.showRuns(fourRuns(), 0.0, 10.0);
    QCoreApplication::processEvents();
    panel.flushChanges();
    return view;
}

void showAt(ChartPanel& panel, QSize size, const std::vector<Sample>& s) {
    panel.resize(size);
    QCoreApplication::processEvents();
    const double t1 = s.empty() ? 1.0 : s.back().t;
    panel.showSamples(s, std::max(0.0, t1 - 10.0), std::max(t1, 10.0));
    QCoreApplication::processEvents();  // the layout a frame leaves to the event loop
    panel.flushChanges();
}

}  // namespace

class TestChartLabels : public QObject {
    Q_OBJECT
  private slots:
    // Every warning fails but the offscreen platform's own, which it gives each time a
    // window's size hints change (showPanel expects it once).
    void init() {
        QTest::failOnWarning(
            QRegularExpression("^(?!This plugin does not support propagateSizeHints).*"));
    }

    // Symmetric data put zero on a tick, where summing the step from the axis' end
    // used to print -2.77556e-17; narrow charts used to elide (-0.…).
    void ticksAreNiceAtEverySize_data() {
        QTest::addColumn<double>("amplitude");
        QTest::addColumn<QSize>("size");
        for (double a : {0.3, 0.15, 0.07, 0.03, 1e-3, 2.5, 40.0, 7e3})
            for (QSize z : {QSize(1100, 800), QSize(554, 888), QSize(484, 480), QSize(484, 510),
                            QSize(484, 540), QSize(484, 600)})
                QTest::addRow("a=%g %dx%d", a, z.width(), z.height()) << a << z;
    }
    void ticksAreNiceAtEverySize() {
        QFETCH(double, amplitude);
        QFETCH(QSize, size);
        ChartPanel panel;
        showPanel(panel);
        showAt(panel, size, sines(amplitude));
        verifyAllAxes(panel,
                      QString("±%1 at %2×%3").arg(amplitude).arg(size.width()).arg(size.height()));
    }

    // Each tick label whole inside its chart, and apart from the other axis' labels: the
    // last x label centred on the plot's right end needs room for its half ("0.0002" was
    // clipped at the phase plane's edge), the lowest y label beside the x labels' row.
    void tickLabelsLieWithinTheChart_data() {
        QTest::addColumn<double>("amplitude");
        QTest::addColumn<double>("pixels");
        for (double a : {2e-4, 1.5e-3, 0.3, 40.0})
            for (double px : {12.0, 20.0, 30.0}) QTest::addRow("a=%g %g px", a, px) << a << px;
    }
    void tickLabelsLieWithinTheChart() {
        QFETCH(double, amplitude);
        QFETCH(double, pixels);
        ChartPanel panel;
        showPanel(panel);
        panel.setStyle(pixels, 1.0);
        showAt(panel, QSize(1100, 1000), sines(amplitude));
        QStringList wrong;
        for (int c = 0; c < ChartPanel::ChartCount; ++c) {
            QWidget* w = panel.plot(ChartPanel::Chart(c)).widget();
            if (w->isHidden()) continue;
            const sa::test::AxisLabels l = sa::test::axisLabels(w);
            const QRectF view = QRectF(w->rect()).adjusted(-0.5, -0.5, 0.5, 0.5);
            const auto box = [](const QRectF& r) {
                return QString("%1,%2 %3×%4").arg(r.x()).arg(r.y()).arg(r.width()).arg(r.height());
            };
            for (std::size_t i = 0; i < l.xBoxes.size(); ++i) {
                if (!view.contains(l.xBoxes[i]))
                    wrong << QString("%1: x label %2 at %3 outside %4")
                                 .arg(ChartPanel::stem(ChartPanel::Chart(c)), l.x[qsizetype(i)],
                                      box(l.xBoxes[i]), box(w->rect()));
                for (std::size_t j = 0; j < l.yBoxes.size(); ++j)
                    if (l.xBoxes[i].intersects(l.yBoxes[j]))
                        wrong << QString("%1: x label %2 over y label %3")
                                     .arg(ChartPanel::stem(ChartPanel::Chart(c)), l.x[qsizetype(i)],
                                          l.y[qsizetype(j)]);
            }
            for (std::size_t j = 0; j < l.yBoxes.size(); ++j)
                if (!view.contains(l.yBoxes[j]))
                    wrong << QString("%1: y label %2 outside")
                                 .arg(ChartPanel::stem(ChartPanel::Chart(c)), l.y[qsizetype(j)]);
        }
        QVERIFY2(wrong.isEmpty(), qPrintable(wrong.join("\n")));
    }

    // The window's smallest chart: each chart's minimum size.
    void smallestChartElidesNothing() {
        ChartPanel panel;
        showPanel(panel);
        for (int c = 0; c < ChartPanel::ChartCount; ++c) {
            QWidget* w = panel.plot(ChartPanel::Chart(c)).widget();
            QVERIFY(w->minimumWidth() <= 240 && w->minimumHeight() <= 200);
            w->setFixedSize(w->minimumSize());
        }
        showAt(panel, panel.minimumSizeHint(), sines(0.05));
        verifyAllAxes(panel, "smallest charts, ±0.05");
        showAt(panel, panel.minimumSizeHint(), sines(0.0123));
        verifyAllAxes(panel, "smallest charts, ±0.0123");
    }

    // A chart at its least size (and wider) keeps its axes and titles whole at every text
    // size the window can set, desktop to presentation with larger text. Qt Charts elides
    // an axis' labels when they and its title take more than 40 % of the room left.
    void leastSizeKeepsEveryText_data() {
        QTest::addColumn<double>("pixels");
        QTest::addColumn<bool>("wide");
        for (double px : {12.0, 13.0, 14.0, 16.0, 18.0, 20.0, 21.0, 23.0, 26.0, 30.0, 34.0})
            for (bool wide : {false, true})
                QTest::addRow("%g px%s", px, wide ? ", wide" : "") << px << wide;
    }
    void leastSizeKeepsEveryText() {
        QFETCH(double, pixels);
        QFETCH(bool, wide);
        ChartPanel panel;
        panel.setStyle(pixels, 2.5);
        showPanel(panel);
        for (int c = 0; c < ChartPanel::ChartCount; ++c) {
            QWidget* w = panel.plot(ChartPanel::Chart(c)).widget();
            w->setFixedSize(std::max(w->minimumWidth(), wide ? 624 : 0), w->minimumHeight());
        }
        for (double a : {0.05, 0.0123}) {
            showAt(panel, panel.minimumSizeHint(), sines(a));
            verifyAllAxes(panel, QString("%1 px text, ±%2").arg(pixels).arg(a));
            for (int c = 0; c < ChartPanel::State; ++c) {
                QWidget* w = panel.plot(ChartPanel::Chart(c)).widget();
                const QString axis = c == ChartPanel::Phase ? "e [rad]" : "t [s]";
                const QString bad = sa::test::wholeText(w, {axis});
                QVERIFY2(bad.isEmpty(), qPrintable(QString("%1 at %2 px text, %3×%4: %5")
                                                       .arg(ChartPanel::stem(ChartPanel::Chart(c)))
                                                       .arg(pixels)
                                                       .arg(w->width())
                                                       .arg(w->height())
                                                       .arg(bad)));
            }
        }
    }

    // Eight runs' names on a chart of presentation text: Qt Charts' row would elide them
    // ("nfts…"); the legend wraps instead, every name whole, inside the view and over the
    // plot area, never on it.
    void manyRunsNamesWrapWhole() {
        ChartPanel panel;
        panel.setStyle(18.0, 2.5);
        showPanel(panel);
        QWidget* view = panel.plot(ChartPanel::Positions).widget();
        view->setFixedSize(700, 420);
        const std::vector<Sample> s = sines(0.05);
        const QStringList names{"nftsmc-t2, Δ = −30 %",   "nftsmc-t2", "nftsmc-t2, Δ = 30 %",
                                "smc, Δ = −30 %",         "nftsmc",    "fsmc",
                                "tsmc, φ = 0.005472 rad", "ctc"};
        std::vector<sa::ui::RunCurves> runs;
        for (int k = 0; k < names.size(); ++k)
            runs.push_back({s, QColor::fromHsv(40 * k, 200, 180), names[k]});
        panel.resize(800, 1200);
        QCoreApplication::processEvents();
        panel.showRuns(runs, 0.0, 10.0);
        QCoreApplication::processEvents();
        panel.flushChanges();
        auto* chartView = qobject_cast<QChartView*>(view);
        QChart* chart = chartView->chart();
        QGraphicsTextItem* legend = nullptr;
        for (QGraphicsItem* item : chart->childItems())
            if (auto* t = dynamic_cast<QGraphicsTextItem*>(item);
                t && t->objectName() == "wrappedLegend")
                legend = t;
        QVERIFY(legend && legend->isVisible());
        const QString text =
            legend->toPlainText().replace(QChar(0x00A0), ' ').replace(QChar(0x2011), '-');
        for (const QString& n : names) QVERIFY2(text.contains(n), qPrintable(n + " in " + text));
        const QRectF r = chartView->mapFromScene(legend->sceneBoundingRect()).boundingRect();
        QVERIFY2(QRectF(view->rect()).contains(r), qPrintable(QString("legend %1,%2 %3×%4")
                                                                  .arg(r.x())
                                                                  .arg(r.y())
                                                                  .arg(r.width())
                                                                  .arg(r.height())));
        // Under the plot area and its x axis' title, clear of the title above.
        const QRectF plot = chart->mapToScene(chart->plotArea()).boundingRect();
        QVERIFY(legend->sceneBoundingRect().top() >=
                plot.bottom() + QFontMetricsF(legend->font()).height());
        QVERIFY(legend->boundingRect().height() > 1.5 * QFontMetricsF(legend->font()).height());
        // The title and the axes stay whole beside it.
        const QString bad = sa::test::wholeText(view, {"t [s]"});
        QVERIFY2(bad.isEmpty(), qPrintable(bad));
    }

    // Several runs in a narrow cell at presentation text (1280 × 720, the charts two by
    // two): the positions chart's title stays whole, and the legend, which wraps, keys the
    // joints' line styles beside the reference and the runs.
    void theJointsAreKeyedInTheLegendNotTheTitle() {
        ChartPanel panel;
        QWidget* view = showFourRuns(panel, 18.0, QSize(430, 380));
        const std::vector<sa::ui::RunCurves> runs = fourRuns();
        QCOMPARE(panel.plot(ChartPanel::Positions).title(), QString("Joint positions"));
        const QString bad = sa::test::wholeText(view, {"t [s]"});
        QVERIFY2(bad.isEmpty(), qPrintable(bad));
        // The key is drawn as strokes (Qt Charts' squares would tell the joints apart by
        // colour alone, which they share): the wrapped legend, in a narrow cell and in a wide
        // one, where every name would fit Qt Charts' row.
        for (const int width : {430, 1100}) {
            view->setFixedSize(width, 380);
            QCoreApplication::processEvents();
            panel.showRuns(runs, 0.0, 10.0);
            panel.flushChanges();
            QChart* chart = qobject_cast<QChartView*>(view)->chart();
            QString text;
            for (QGraphicsItem* item : chart->childItems())
                if (auto* t = dynamic_cast<QGraphicsTextItem*>(item);
                    t && t->objectName() == "wrappedLegend" && t->isVisible())
                    text = t->toPlainText().replace(QChar(0x00A0), ' ').replace(QChar(0x2011), '-');
            for (const QString& n : QStringList{"joint 1", "joint 2", "reference"} + kFourLaws)
                QVERIFY2(text.contains(n),
                         qPrintable(QString("%1 in '%2' at %3 px").arg(n, text).arg(width)));
            QCOMPARE(text.count("reference"), 1);  // one reference entry
            QVERIFY(!chart->legend()->isVisible());
        }
    }

    // Presentation mode at 1280 × 720 gives the positions chart a cell of about 322 × 265
    // px at 20 px text: four runs' legend must leave the plot its axis (its ticks read
    // "…" and its title was gone when the legend took four lines of it).
    void aLegendLeavesTheAxisItsRoom() {
        ChartPanel panel;
        QWidget* view = showFourRuns(panel, 20.0, QSize(322, 265));
        // What Qt Charts draws: no label cut to "…".
        QStringList drawn;
        for (QGraphicsItem* item : qobject_cast<QChartView*>(view)->chart()->scene()->items())
            if (auto* t = dynamic_cast<QGraphicsTextItem*>(item); t && t->isVisible())
                drawn << t->toPlainText();
        for (const QString& t : drawn)
            QVERIFY2(!t.contains(QChar(0x2026)) && !t.contains("..."),
                     qPrintable("'" + t + "' in " + drawn.join('|')));
        const QString bad = sa::test::wholeText(view, {"t [s]"});
        QVERIFY2(bad.isEmpty(), qPrintable(bad));
    }

    // The README's own figure: :paper-sine for 5 s, as `run --plots` draws it.
    void paperSineShowsZeroAsZero() {
        sa::Simulation sim(sa::io::loadScenario(":paper-sine").scenario);
        for (int i = 0; i < 5000; ++i) sim.step();
        ChartPanel panel;
        showPanel(panel);
        const std::vector<Sample>& s = sim.recorder().samples();
        for (QSize z : {QSize(960, 540), QSize(1100, 800)}) {
            panel.resize(z);
            QCoreApplication::processEvents();
            panel.showSamples(s, 0.0, s.back().t);
            QCoreApplication::processEvents();
            verifyAllAxes(panel, QString(":paper-sine at %1×%2").arg(z.width()).arg(z.height()));
        }
    }
};

QTEST_MAIN(TestChartLabels)
#include "test_chart_labels.moc"
