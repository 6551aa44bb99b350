// The window's Robustness map: a background sweep of the current scenario whose cells
// equal single runs of the scenarios they stand for, a cancel that stops it, and bad
// axes refused by name.
#include <QApplication>
#include <QSignalSpy>
#include <QTest>

#include <QComboBox>
#include <QFontMetricsF>
#include <algorithm>
#include <cmath>

#include "io/ScenarioIo.h"
#include "plot/HeatMapView.h"
#include "run/Runner.h"
#include "tools/RobustnessMap.h"

using namespace sa;
using namespace sa::ui;

namespace {

Scenario shortSine(double duration) {
    Scenario s = io::loadScenario(":paper-sine").scenario;
    s.plant.kind = PlantKind::Analytic;
    s.loop.duration = duration;
    return s;
}

SweepAxis axis(const char* path, double from, double to, std::size_t n) {
    return {*findScenarioField(path), from, to, n};
}

}  // namespace

class TestRobustnessMap : public QObject {
    Q_OBJECT
  private slots:
    void cellsAreTheRunsTheyStandFor() {
        RobustnessMap map;
        QString error;
        QVERIFY2(map.startSweep(shortSine(0.3),
                                {axis("uncertainty.percent", -20, 40, 3),
                                 axis("disturbance.amplitude", 0.5, 2, 2)},
                                &error),
                 qPrintable(error));
        QSignalSpy done(&map, &RobustnessMap::sweepFinished);
        QVERIFY(done.wait(60'000));
        QVERIFY(!map.sweeping());
        for (const ControllerKind k : {ControllerKind::Smc, ControllerKind::NftsmcT2}) {
            map.setSelection(k, 0);  // RMS error
            const HeatMapData& d = map.view().data();
            QCOMPARE(d.x, (std::vector<double>{-20, 10, 40}));
            QCOMPARE(d.y, (std::vector<double>{0.5, 2}));
            for (std::size_t c = 0; c < d.kind.size(); ++c) {
                QCOMPARE(d.kind[c], CellKind::Value);
                const std::optional<Scenario> s = map.scenarioOfCell(c);
                QVERIFY(s);
                QVERIFY(s->control.controller.kind == k);
                QCOMPARE(s->uncertainty.percent, d.x[c % 3]);
                QCOMPARE(s->disturbance.amplitude, d.y[c / 3]);
                const RunResult r = simulate(*s);
                QCOMPARE(d.value[c], std::max(r.joints[0].rmsError, r.joints[1].rmsError));
            }
        }
    }
    void clickingACellHandsOverItsScenario() {
        RobustnessMap map;
        QString error;
        QVERIFY(map.startSweep(
            shortSine(0.1),
            {axis("uncertainty.percent", 0, 20, 2), axis("disturbance.amplitude", 1, 2, 2)},
            &error));
        QSignalSpy done(&map, &RobustnessMap::sweepFinished);
        QVERIFY(done.wait(60'000));
        map.setSelection(ControllerKind::Sta, 0);
        map.resize(600, 500);
        map.show();
        QSignalSpy chosen(&map, &RobustnessMap::runChosen);
        HeatMapView& v = map.view();
        // The upper-right cell: the largest uncertainty and disturbance.
        QTest::mouseClick(&v, Qt::LeftButton, {}, QPoint(v.width() - 120, 40));
        QCOMPARE(chosen.size(), 1);
        const int cell = chosen.front().at(0).toInt();
        const Scenario s = *map.scenarioOfCell(std::size_t(cell));
        QCOMPARE(s.uncertainty.percent, 20.0);
        QCOMPARE(s.disturbance.amplitude, 2.0);
        QVERIFY(s.control.controller.kind == ControllerKind::Sta);
        QCOMPARE(map.nameOfCell(std::size_t(cell)),
                 QString("sta, Δ = 20 %, A = 2"));  // in the tables' symbols and units
    }
    // Each tick names a column's or a row's value and stands at its centre (round ticks
    // of the span would fall between the cells: -50, 0, 50, 100 under -40, 20, 80); a grid
    // too fine for every label names every k-th, still at centres.
    void ticksStandAtTheCellsCentres() {
        for (const std::size_t n : {std::size_t(3), std::size_t(40)}) {
            HeatMapData d;
            for (std::size_t i = 0; i < n; ++i) d.x.push_back(-40.0 + 60.0 * double(i));
            d.y = {0.5, 1.0, 1.5, 2.0};
            d.value.assign(d.x.size() * d.y.size(), 1.0);
            d.kind.assign(d.value.size(), CellKind::Value);
            HeatMapView v;
            v.resize(600, 400);
            v.setData(d, {});
            for (const bool x : {true, false}) {
                const std::vector<HeatMapView::AxisTick> ticks = v.ticks(x);
                const std::vector<double>& values = x ? d.x : d.y;
                QVERIFY(ticks.size() >= 2);
                QVERIFY(ticks.size() <= values.size());
                const QFontMetricsF fm(v.font());
                for (std::size_t k = 0; k < ticks.size(); ++k) {
                    const auto i = std::size_t(
                        std::find(values.begin(), values.end(), ticks[k].value) - values.begin());
                    QVERIFY2(i < values.size(), qPrintable(QString::number(ticks[k].value)));
                    QCOMPARE(ticks[k].label, QString::number(ticks[k].value, 'g', 4));
                    // The cell's centre: the same cell a cell width's half less a pixel
                    // either side, another one a pixel beyond.
                    const double half =
                        (x ? 600.0 - 64 - 112 : 400.0 - 28 - 46) / double(values.size()) / 2;
                    const auto cellAt = [&](double along) {
                        const QPoint p = x ? QPoint(int(std::lround(along)), 200)
                                           : QPoint(300, int(std::lround(along)));
                        const std::optional<std::size_t> c = v.cellAt(p);
                        return c ? (x ? *c % d.x.size() : *c / d.x.size()) : values.size();
                    };
                    QCOMPARE(cellAt(ticks[k].px), i);
                    QCOMPARE(cellAt(ticks[k].px - half + 1.5), i);
                    QCOMPARE(cellAt(ticks[k].px + half - 1.5), i);
                    // Labels apart from each other.
                    if (k > 0 && x)
                        QVERIFY(ticks[k].px - ticks[k - 1].px >
                                fm.horizontalAdvance(ticks[k].label));
                }
            }
        }
    }
    // The fields to sweep are listed in the tables' words; the grid asked for is by path.
    void theFieldsAreListedInWords() {
        RobustnessMap map;
        const auto* x = map.findChild<QComboBox*>("sweepField1");
        const auto* y = map.findChild<QComboBox*>("sweepField2");
        QVERIFY(x && y);
        QCOMPARE(x->currentText(), QString("Δ parameter error [%]"));
        QCOMPARE(y->currentText(), QString("A scale"));
        for (int i = 0; i < x->count(); ++i)
            QVERIFY2(x->itemText(i) != x->itemData(i).toString(), qPrintable(x->itemText(i)));
        QString error;
        const std::vector<SweepAxis> grid = map.requestedGrid(&error);
        QCOMPARE(grid.size(), std::size_t(2));
        QCOMPARE(grid[0].field.path, std::string("uncertainty.percent"));
        QCOMPARE(grid[1].field.path, std::string("disturbance.amplitude"));
    }
    void cancelStopsTheSweep() {
        RobustnessMap map;
        QString error;
        QVERIFY(map.startSweep(
            shortSine(20.0),
            {axis("uncertainty.percent", -20, 40, 20), axis("disturbance.amplitude", 0.5, 2, 20)},
            &error));
        QVERIFY(map.sweeping());
        map.cancelSweep();  // joins: returns once every thread has left its chunk
        QVERIFY(!map.sweeping());
        QVERIFY(map.csv().isEmpty());  // nothing half-done is shown
    }
    void refusesBadAxesByName() {
        RobustnessMap map;
        QString error;
        QVERIFY(!map.startSweep(
            shortSine(1.0),
            {axis("uncertainty.percent", -80, 40, 3), axis("disturbance.amplitude", 0.5, 2, 2)},
            &error));
        // The words of `sweep --vary`, from the same rule (SweepAxis::refusal).
        QVERIFY2(error.startsWith("uncertainty.percent = -80 lies outside the field's range"),
                 qPrintable(error));
        QVERIFY(!map.startSweep(
            shortSine(1.0),
            {axis("plant.substeps", 1, 2, 3), axis("disturbance.amplitude", 0.5, 2, 2)}, &error));
        QVERIFY2(error.contains("plant.substeps is a whole number"), qPrintable(error));
        QVERIFY(!map.startSweep(
            shortSine(20.0),
            {axis("uncertainty.percent", -20, 40, 100), axis("disturbance.amplitude", 0.5, 2, 100)},
            &error));
        QVERIFY2(error.contains("80000 runs"), qPrintable(error));
        QVERIFY(!map.sweeping());
    }
};

QTEST_MAIN(TestRobustnessMap)
#include "test_robustness_map.moc"
