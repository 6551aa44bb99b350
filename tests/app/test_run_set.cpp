// RunSet: the window's lockstep of several runs is the same experiment as `compare`,
// a run added late catches up to the same figures, and removing a run frees it.
#include <QTest>

#include <cmath>
#include <cstring>
#include <vector>

#include "control/ControllerRegistry.h"
#include "io/ScenarioIo.h"
#include "run/ParallelRunner.h"
#include "run/RunSet.h"

namespace {

// The scenarios `slidingarm compare :paper-table1` runs: one per law, in the registry's order.
std::vector<sa::Scenario> table1(double duration = 0.0) {
    sa::Scenario base = sa::io::loadScenario(":paper-table1").scenario;
    if (duration > 0.0) base.loop.duration = duration;
    std::vector<sa::Scenario> out;
    for (sa::ControllerKind k : sa::allControllers()) {
        out.push_back(base);
        out.back().control.controller.kind = k;
    }
    return out;
}

// Every figure of both joints within tol of the other's.
QString differs(const std::array<sa::JointMetrics, 2>& a, const std::array<sa::JointMetrics, 2>& b,
                double tol) {
    for (int j = 0; j < 2; ++j) {
        const auto close = [&](double x, double y) { return std::abs(x - y) <= tol; };
        const auto closeOpt = [&](std::optional<double> x, std::optional<double> y) {
            return x.has_value() == y.has_value() && (!x || close(*x, *y));
        };
        if (!close(a[j].rmsError, b[j].rmsError) ||
            !closeOpt(a[j].maxErrorAfter, b[j].maxErrorAfter) ||
            !closeOpt(a[j].settlingTime, b[j].settlingTime) ||
            !close(a[j].torqueEnergy, b[j].torqueEnergy) ||
            !close(a[j].chattering, b[j].chattering) || !close(a[j].maxTorque, b[j].maxTorque))
            return QStringLiteral("joint %1: rms %2 vs %3, ∫τ² %4 vs %5")
                .arg(j + 1)
                .arg(a[j].rmsError, 0, 'g', 17)
                .arg(b[j].rmsError, 0, 'g', 17)
                .arg(a[j].torqueEnergy, 0, 'g', 17)
                .arg(b[j].torqueEnergy, 0, 'g', 17);
    }
    return {};
}

}  // namespace

class TestRunSet : public QObject {
    Q_OBJECT
  private slots:
    // "All controllers" on :paper-table1 in lockstep against compare's runAll.
    void lockstepGivesTheComparisonsFigures() {
        const std::vector<sa::Scenario> scenarios = table1();
        QCOMPARE(scenarios.size(), std::size_t{8});
        const std::vector<sa::RunResult> expected = sa::runAll(scenarios);
        sa::RunSet set(0);
        for (const sa::Scenario& s : scenarios)
            set.add(s, std::string(sa::toString(s.control.controller.kind)));
        QVERIFY(set.full());
        long n = 0;
        while (set.step()) ++n;
        QCOMPARE(n, 20000L);
        QVERIFY(!set.running());
        for (std::size_t i = 0; i < scenarios.size(); ++i) {
            const sa::Run& r = set.runs()[i];
            QCOMPARE(r.sim->stepCount(), expected[i].steps);
            QVERIFY(r.sim->status() == expected[i].status);
            const QString d = differs(r.sim->metrics().joints(), expected[i].joints, 1e-12);
            QVERIFY2(d.isEmpty(), qPrintable(QString::fromStdString(r.name) + ": " + d));
        }
    }

    // Added at t = 2 s, a run lags, catches up, joins the lockstep and ends as if it
    // had been there from the start.
    void aRunAddedLateCatchesUpAndJoins() {
        const std::vector<sa::Scenario> scenarios = table1(4.0);
        const std::vector<sa::RunResult> expected = sa::runAll(scenarios);
        sa::RunSet set(0);
        const int first = set.add(scenarios[0], "nftsmc-t2");
        for (int i = 0; i < 2000; ++i) QVERIFY(set.step());
        const int late = set.add(scenarios[5], "smc");
        QVERIFY(set.lagging(*set.find(late)));
        QVERIFY(!set.lagging(*set.find(first)));
        QCOMPARE(set.find(late)->sim->time(), 0.0);
        // A step of the set leaves the lagging run where it was.
        QVERIFY(set.step());
        QCOMPARE(set.find(late)->sim->stepCount(), 0L);
        long caught = 0;
        std::vector<int> seen;
        while (set.anyLagging())
            caught += set.catchUp(300, [&](int id, const sa::Sample&) { seen.push_back(id); });
        QCOMPARE(caught, 2001L);
        QCOMPARE(seen.size(), std::size_t{2001});
        QCOMPARE(set.find(late)->sim->stepCount(), set.steps());
        while (set.step()) {
        }
        QVERIFY(differs(set.find(first)->sim->metrics().joints(), expected[0].joints, 0).isEmpty());
        QVERIFY(differs(set.find(late)->sim->metrics().joints(), expected[5].joints, 0).isEmpty());
    }

    void removingARunFreesItAndKeepsTheOthers() {
        const std::vector<sa::Scenario> scenarios = table1(0.1);
        sa::RunSet set(1000);
        const int a = set.add(scenarios[0], "a");
        const int b = set.add(scenarios[1], "b");
        for (int i = 0; i < 50; ++i) set.step();
        QCOMPARE(set.find(b)->sim->recorder().samples().size(), std::size_t{50});
        QVERIFY(set.remove(b));
        QVERIFY(!set.remove(b));
        QVERIFY(set.find(b) == nullptr);
        QCOMPARE(set.size(), std::size_t{1});
        QCOMPARE(set.find(a)->sim->stepCount(), 50L);
        // Ids are not reused: a new run is told from the removed one.
        QVERIFY(set.add(scenarios[1], "b again") > b);
    }

    // A branch with unchanged settings continues exactly as the original did, bit for bit,
    // on both plants and for laws with and without a state of their own.
    void aBranchWithTheSameSettingsRepeatsTheOriginal_data() {
        QTest::addColumn<int>("law");
        QTest::addColumn<bool>("bullet");
        for (int law : {0, 2, 7})  // nftsmc-t2, fsmc (adaptive), sta (integral)
            for (bool bullet : {false, true})
                QTest::addRow("%s on %s",
                              sa::toString(sa::allControllers()[std::size_t(law)]).data(),
                              bullet ? "bullet" : "analytic")
                    << law << bullet;
    }
    void aBranchWithTheSameSettingsRepeatsTheOriginal() {
        QFETCH(int, law);
        QFETCH(bool, bullet);
        sa::Scenario s = table1(1.0)[std::size_t(law)];
        if (!bullet) s.plant.kind = sa::PlantKind::Analytic;
        sa::RunSet set(2000);
        const int a = set.add(s, "original");
        for (int i = 0; i < 600; ++i) set.step();
        const long at = 437;  // between two snapshots: re-simulated from the one at 400
        const int b = set.branch(a, at, s, "branch");
        const sa::Run& branch = *set.find(b);
        QCOMPARE(branch.branchedAt, at);
        QCOMPARE(branch.sim->stepCount(), at);
        QVERIFY(set.lagging(branch));
        while (set.catchUp(1000) > 0) {
        }
        while (set.step()) {
        }
        const auto& original = set.find(a)->sim->recorder().samples();
        const auto& continued = branch.sim->recorder().samples();
        QCOMPARE(continued.size(), std::size_t(1000 - at));
        QVERIFY(std::memcmp(continued.data(), original.data() + at,
                            continued.size() * sizeof(sa::Sample)) == 0);
        QVERIFY(differs(branch.sim->metrics().joints(), set.find(a)->sim->metrics().joints(), 0)
                    .isEmpty());
    }

    void aBranchWithOtherGainsGoesItsOwnWay() {
        sa::Scenario s = table1(1.0)[0];
        sa::RunSet set(0);
        const int a = set.add(s, "original");
        for (int i = 0; i < 500; ++i) set.step();
        sa::Scenario changed = s;
        changed.control.reaching.k01 *= 2.0;
        const int b = set.branch(a, 300, changed, "k01 doubled");
        QCOMPARE(set.find(b)->sim->scenario().control.reaching.k01, changed.control.reaching.k01);
        QCOMPARE(set.find(a)->sim->scenario().control.reaching.k01, s.control.reaching.k01);
        // Held, it waits where it branched; let go, it catches up.
        set.hold(b, true);
        QVERIFY(!set.catchingUp());
        QCOMPARE(set.catchUp(1000), 0L);
        set.hold(b, false);
        QCOMPARE(set.catchUp(1000), 200L);
        QVERIFY(set.find(b)->sim->metrics().joints()[0].torqueEnergy !=
                set.find(a)->sim->metrics().joints()[0].torqueEnergy);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, set.branch(99, 10, s, "none"));
        QVERIFY_THROWS_EXCEPTION(std::out_of_range, set.branch(a, 900, s, "future"));
    }

    void aNinthRunIsRefused() {
        sa::RunSet set(0);
        for (const sa::Scenario& s : table1(0.1)) set.add(s, "x");
        QVERIFY_THROWS_EXCEPTION(std::length_error, set.add(table1(0.1)[0], "ninth"));
    }

    void resetTakesEveryRunAndTheClockBackToZero() {
        sa::RunSet set(0);
        const std::vector<sa::Scenario> scenarios = table1(0.1);
        set.add(scenarios[2], "fsmc");
        for (int i = 0; i < 30; ++i) set.step();
        set.add(scenarios[3], "tsmc");
        set.reset();
        QCOMPARE(set.steps(), 0L);
        for (const sa::Run& r : set.runs()) QCOMPARE(r.sim->stepCount(), 0L);
        QVERIFY(!set.anyLagging());
    }

    // A run at half the set's rate steps every other period and stays in the lockstep.
    void aRunAtAnotherRateKeepsTheSameTime() {
        std::vector<sa::Scenario> scenarios = table1(0.2);
        scenarios[1].loop.rate = 500.0;
        sa::RunSet set(0);
        set.add(scenarios[0], "1 kHz");
        const int slow = set.add(scenarios[1], "500 Hz");
        for (int i = 0; i < 100; ++i) set.step();
        QCOMPARE(set.find(slow)->sim->stepCount(), 50L);
        QVERIFY(!set.anyLagging());
    }
};

QTEST_GUILESS_MAIN(TestRunSet)
#include "test_run_set.moc"
