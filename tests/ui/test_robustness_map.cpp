// The window's Robustness map: a background sweep of the current scenario whose cells
// equal single runs of the scenarios they stand for, a cancel that stops it, and bad
// axes refused by name.
#include <QApplication>
#include <QSignalSpy>
#include <QTest>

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
                 QString("sta @ uncertainty.percent = 20, disturbance.amplitude = 2"));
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
