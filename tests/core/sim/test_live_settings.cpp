// Which new settings act at once: those whose table does not mark them needsReset.
#include <QTest>

#include "sim/LiveSettings.h"
#include "sim/ScenarioDifference.h"
#include "sim/Simulation.h"

class TestLiveSettings : public QObject {
    Q_OBJECT
  private slots:
    void gainsActTheRestWaits() {
        const sa::Scenario running;
        sa::Scenario posted = running;
        posted.control.reaching.k01 = 7.0;
        posted.disturbance.amplitude = 2.0;
        posted.loop.rate = 500.0;                     // needsReset
        posted.initial.q1 = 0.3;                      // the initial state: at a reset
        posted.plant.kind = sa::PlantKind::Analytic;  // the plant: at a reset
        posted.control.fsmc.g0 = 2.0;                 // needsReset in the fsmc table
        const sa::Scenario live = sa::liveSettings(running, posted);
        QCOMPARE(live.control.reaching.k01, 7.0);
        QCOMPARE(live.disturbance.amplitude, 2.0);
        QCOMPARE(live.loop.rate, running.loop.rate);
        QCOMPARE(live.initial.q1, running.initial.q1);
        QVERIFY(live.plant.kind == running.plant.kind);
        QCOMPARE(live.control.fsmc.g0, running.control.fsmc.g0);
        QCOMPARE(sa::describeChange(running, live),
                 std::string("k01 = 7, disturbance.amplitude = 2"));
    }

    void theSimulationRunsWithExactlyThose() {
        sa::Scenario s;
        s.plant.kind = sa::PlantKind::Analytic;
        sa::Simulation sim(s);
        sa::Scenario posted = s;
        posted.control.nftsmc.beta = 1.2;
        posted.loop.rate = 250.0;
        posted.initial.dq2 = 0.5;
        sim.setScenario(posted);
        QVERIFY(sim.activeScenario() == sa::liveSettings(s, posted));
        QVERIFY(sim.scenario() == posted);
    }

    // Field by field, what a branch's --set may change: the gains and the disturbance,
    // not the initial state, the plant or a needsReset field.
    void actsLiveFollowsTheTables() {
        for (const char* path : {"reaching.k01", "disturbance.amplitude", "nftsmc.beta",
                                 "loop.duration", "loop.torqueLimit"})
            QVERIFY2(sa::actsLive(*sa::findScenarioField(path)), path);
        for (const char* path :
             {"initial.q1", "initial.dq2", "loop.rate", "loop.settleWindow", "fsmc.g0"})
            QVERIFY2(!sa::actsLive(*sa::findScenarioField(path)), path);
        int live = 0, waiting = 0;
        for (const std::string& path : sa::scenarioFieldPaths())
            (sa::actsLive(*sa::findScenarioField(path)) ? live : waiting) += 1;
        QVERIFY(live > 20 && waiting >= 9);
    }
};

QTEST_APPLESS_MAIN(TestLiveSettings)
#include "test_live_settings.moc"
