// Snapshots of a run: resuming from one reproduces the original continuation bit for bit
// for every law on both plants, with disturbance and uncertainty on; a branch (restore, then
// new settings) differs from the original after the branch point and equals the changed
// scenario run from the same state.
#include <QTest>

#include <stdexcept>

#include "RunCompare.h"

namespace {

using namespace sa::test;

constexpr long kT1 = 1000;  // steps: the snapshot at 1 s (1 kHz)
constexpr long kT2 = 1600;  // the end of the comparison

void addEveryLawOnBothPlants() {
    QTest::addColumn<int>("plant");
    QTest::addColumn<int>("law");
    for (sa::PlantKind plant : {sa::PlantKind::Analytic, sa::PlantKind::Bullet})
        for (sa::ControllerKind law : sa::allControllers()) {
            const std::string row =
                std::string(sa::toString(law)) + " on " + std::string(sa::toString(plant));
            QTest::newRow(row.c_str()) << static_cast<int>(plant) << static_cast<int>(law);
        }
}

sa::Scenario rowScenario() {
    QFETCH(int, plant);
    QFETCH(int, law);
    return disturbed(static_cast<sa::PlantKind>(plant), static_cast<sa::ControllerKind>(law));
}

// Samples of `all` from index `from` on.
std::vector<sa::Sample> tail(const std::vector<sa::Sample>& all, long from) {
    return {all.begin() + from, all.end()};
}

}  // namespace

class TestSnapshot : public QObject {
    Q_OBJECT
  private slots:
    void resumingReproducesTheContinuation_data() { addEveryLawOnBothPlants(); }
    void resumingReproducesTheContinuation() {
        const sa::Scenario s = rowScenario();
        sa::Simulation a(s);
        runTo(a, kT1);
        const sa::Snapshot snap = a.snapshot();
        runTo(a, kT2);
        QCOMPARE(a.status(), sa::RunStatus::Running);
        const std::vector<sa::Sample> original = tail(a.recorder().samples(), kT1);

        sa::Simulation b(s);  // fresh, of the same scenario
        b.restore(snap);
        QCOMPARE(b.stepCount(), kT1);
        QCOMPARE(b.time(), snap.t);
        QVERIFY(b.recorder().samples().empty());
        QVERIFY(sameSample(b.lastSample(), a.recorder().samples()[kT1 - 1]));
        runTo(b, kT2);
        const long diff = firstDifference(b.recorder().samples(), original);
        QVERIFY2(diff < 0,
                 ("the resumed run differs at step " + std::to_string(kT1 + diff + 1)).c_str());
        QVERIFY(sameMetrics(b.metrics(), a.metrics()));
        QVERIFY(b.snapshot().plant == a.snapshot().plant);
        QVERIFY(b.snapshot().controller == a.snapshot().controller);

        // Rewinding the run that went on, in its own (used) plant and law, gives it again.
        a.restore(snap);
        runTo(a, kT2);
        QCOMPARE(firstDifference(a.recorder().samples(), original), -1L);
        QVERIFY(sameMetrics(a.metrics(), b.metrics()));
    }

    void resumingOnEveryPlantVariant_data() {
        QTest::addColumn<int>("plant");
        QTest::addColumn<int>("substeps");
        QTest::addColumn<bool>("rk4");
        QTest::newRow("bullet, RK4") << static_cast<int>(sa::PlantKind::Bullet) << 1 << true;
        QTest::newRow("bullet, 3 substeps")
            << static_cast<int>(sa::PlantKind::Bullet) << 3 << false;
        QTest::newRow("analytic, 3 substeps")
            << static_cast<int>(sa::PlantKind::Analytic) << 3 << false;
        QTest::newRow("paper") << static_cast<int>(sa::PlantKind::Paper) << 1 << false;
    }
    void resumingOnEveryPlantVariant() {
        QFETCH(int, plant);
        QFETCH(int, substeps);
        QFETCH(bool, rk4);
        for (sa::ControllerKind law : {sa::ControllerKind::Fsmc, sa::ControllerKind::Sta}) {
            sa::Scenario s = disturbed(static_cast<sa::PlantKind>(plant), law);
            s.plant.substeps = substeps;
            s.plant.bulletRK4 = rk4;
            sa::Simulation a(s);
            runTo(a, kT1);
            const sa::Snapshot snap = a.snapshot();
            runTo(a, kT2);
            sa::Simulation b(s);
            b.restore(snap);
            runTo(b, kT2);
            QCOMPARE(firstDifference(b.recorder().samples(), tail(a.recorder().samples(), kT1)),
                     -1L);
            QVERIFY(sameMetrics(b.metrics(), a.metrics()));
        }
    }

    void aStatefulLawCarriesItsState_data() { addEveryLawOnBothPlants(); }
    void aStatefulLawCarriesItsState() {
        // The registry names the laws with state; their snapshots hold it, non-zero by 1 s.
        const sa::Scenario s = rowScenario();
        sa::Simulation a(s);
        runTo(a, kT1);
        const sa::Snapshot snap = a.snapshot();
        const bool stateful = !sa::controllerEntry(s.control.controller.kind).stateName.empty();
        QCOMPARE(!snap.controller.empty(), stateful);
        if (stateful) QVERIFY(a.controller().stateNorm() != sa::Vec2::Zero());
    }

    void aBranchDiffersAndEqualsTheChangedRun_data() { addEveryLawOnBothPlants(); }
    void aBranchDiffersAndEqualsTheChangedRun() {
        const sa::Scenario s = rowScenario();
        const std::string gain = gainOf(s.control.controller.kind);
        QVERIFY2(!gain.empty(), "no gain chosen for this law");
        sa::Simulation a(s);
        runTo(a, kT1);
        const sa::Snapshot snap = a.snapshot();
        runTo(a, kT2);
        const std::vector<sa::Sample> original = tail(a.recorder().samples(), kT1);

        for (const auto& [path, factor] :
             {std::pair<std::string, double>{gain, 2.0},
              std::pair<std::string, double>{"uncertainty.percent", 3.0}}) {
            const sa::Scenario changed = scaled(snap.scenario, path, factor);
            QVERIFY(changed != snap.scenario);
            sa::Simulation branch(s);
            branch.restore(snap);
            branch.setScenario(changed);
            runTo(branch, kT2);
            const auto& got = branch.recorder().samples();
            QCOMPARE(got.size(), original.size());
            // A new gain acts on the first step's torque, a new plant on the second's state.
            const long firstDiff = firstDifference(got, original);
            QVERIFY2(firstDiff >= 0 && firstDiff <= 1,
                     (path + ": first difference at " + std::to_string(firstDiff)).c_str());

            // The reference: the changed scenario's own Simulation, restored to the same state.
            sa::Snapshot from = snap;
            from.scenario = changed;
            sa::Simulation reference(changed);
            reference.restore(from);
            runTo(reference, kT2);
            const long diff = firstDifference(got, reference.recorder().samples());
            QVERIFY2(diff < 0,
                     (path + ": the branch differs from the reference at " + std::to_string(diff))
                         .c_str());
            QVERIFY(sameMetrics(branch.metrics(), reference.metrics()));
        }
    }

    void aStateThatDoesNotFitIsRefused() {
        const sa::Scenario s = disturbed(sa::PlantKind::Bullet, sa::ControllerKind::Sta);
        sa::Simulation a(s);
        runTo(a, 100);
        const sa::Snapshot good = a.snapshot();
        runTo(a, 200);

        sa::Snapshot badLaw = good;
        badLaw.controller.push_back(0.0);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, a.restore(badLaw));
        sa::Snapshot badPlant = good;
        badPlant.plant.pop_back();
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, a.restore(badPlant));
        sa::Snapshot badScenario = good;
        badScenario.scenario.loop.rate = -1.0;
        QVERIFY_THROWS_EXCEPTION(sa::ValidationError, a.restore(badScenario));
        // Refused: the run is where it was.
        QCOMPARE(a.stepCount(), 200L);
        QCOMPARE(a.recorder().samples().size(), std::size_t{200});
        // A law of another kind has another state: smc has none.
        sa::Snapshot otherLaw = good;
        otherLaw.scenario.control.controller.kind = sa::ControllerKind::Smc;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, a.restore(otherLaw));
    }
};

QTEST_APPLESS_MAIN(TestSnapshot)
#include "test_snapshot.moc"
