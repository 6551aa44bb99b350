// The snapshot log of a run: seek() to any step gives the sample recorded there, across
// changes of settings and branches; the log stays under its cap over long runs.
#include <QTest>

#include <stdexcept>

#include "RunCompare.h"
#include "sim/SnapshotLog.h"

namespace {

using namespace sa::test;

// Steps sim to n, offering it to log before the first step and after every step (offering
// twice at one step keeps one snapshot).
void runLogged(sa::Simulation& sim, sa::SnapshotLog& log, long n) {
    log.offer(sim);
    while (sim.stepCount() < n && sim.status() != sa::RunStatus::Diverged) {
        sim.step();
        log.offer(sim);
    }
}

// The sample the run recorded at step n ≥ 1 (the recorder's index n − 1).
const sa::Sample& recordedAt(const sa::Simulation& sim, long n) {
    return sim.recorder().samples()[static_cast<std::size_t>(n - 1)];
}

std::size_t summedBytes(const sa::SnapshotLog& log) {
    std::size_t sum = 0;
    for (const sa::Snapshot& s : log.snapshots()) sum += s.bytes();
    return sum;
}

}  // namespace

class TestSnapshotLog : public QObject {
    Q_OBJECT
  private slots:
    void seekGivesTheRecordedSample_data() {
        QTest::addColumn<int>("plant");
        QTest::addColumn<int>("law");
        QTest::newRow("fsmc on bullet") << static_cast<int>(sa::PlantKind::Bullet)
                                        << static_cast<int>(sa::ControllerKind::Fsmc);
        QTest::newRow("nftsmc-t2 on bullet") << static_cast<int>(sa::PlantKind::Bullet)
                                             << static_cast<int>(sa::ControllerKind::NftsmcT2);
        QTest::newRow("sta on analytic") << static_cast<int>(sa::PlantKind::Analytic)
                                         << static_cast<int>(sa::ControllerKind::Sta);
    }
    void seekGivesTheRecordedSample() {
        QFETCH(int, plant);
        QFETCH(int, law);
        const sa::Scenario s =
            disturbed(static_cast<sa::PlantKind>(plant), static_cast<sa::ControllerKind>(law));
        sa::Simulation sim(s);
        sa::SnapshotLog log;  // every 0.1 s: 100 steps at 1 kHz
        runLogged(sim, log, 1000);
        QCOMPARE(log.stride(), 100L);
        QCOMPARE(log.size(), std::size_t{11});  // steps 0, 100, ..., 1000

        const sa::Snapshot atStart = seek(log, 0);
        QCOMPARE(atStart.step, 0L);
        for (long n : {1L, 2L, 99L, 100L, 101L, 150L, 257L, 999L, 1000L}) {
            const sa::Snapshot got = seek(log, n);
            QCOMPARE(got.step, n);
            QVERIFY2(sameSample(got.last, recordedAt(sim, n)),
                     ("step " + std::to_string(n)).c_str());
            QCOMPARE(got.metrics.samples(), n);
        }
        // A seek's state goes on as the run did.
        sa::Simulation scratch(s);
        scratch.restore(seek(log, 257));
        runTo(scratch, 1000);
        QVERIFY(sameMetrics(scratch.metrics(), sim.metrics()));
        QVERIFY(scratch.snapshot().controller == sim.snapshot().controller);
        QVERIFY(scratch.snapshot().plant == sim.snapshot().plant);
    }

    void seekFollowsChangesOfSettings() {
        // A gain changed between grid points must not be lost to a re-simulation that starts
        // from the grid point before it.
        const sa::Scenario s = disturbed(sa::PlantKind::Bullet, sa::ControllerKind::Fsmc);
        sa::Simulation sim(s);
        sa::SnapshotLog log;
        runLogged(sim, log, 250);
        sim.setScenario(scaled(s, "reaching.k01", 3.0));
        runLogged(sim, log, 610);
        sim.setScenario(scaled(sim.scenario(), "uncertainty.percent", 2.0));
        runLogged(sim, log, 800);
        QCOMPARE(log.size(), std::size_t{11});  // 0, 100, 200, 251, 300, ..., 600, 611, 700, 800
        for (long n : {250L, 251L, 252L, 299L, 610L, 611L, 612L, 650L, 800L})
            QVERIFY2(sameSample(seek(log, n).last, recordedAt(sim, n)),
                     ("step " + std::to_string(n)).c_str());
    }

    void aBranchLogGoesOnFromItsBranchPoint() {
        const sa::Scenario s = disturbed(sa::PlantKind::Bullet, sa::ControllerKind::Sta);
        sa::Simulation original(s);
        sa::SnapshotLog log;
        runLogged(original, log, 500);

        for (long at : {150L, 200L}) {        // off the grid and on it
            sa::SnapshotLog branchLog = log;  // the branch shares the history before `at`
            sa::Simulation branch(s);
            branch.restore(seek(log, at));
            branch.setScenario(scaled(branch.scenario(), "sta.L", 2.0));
            runLogged(branch, branchLog, 450);
            QCOMPARE(branchLog.atOrBefore(at)->step, at);
            QCOMPARE(branchLog.atOrBefore(at)->scenario, branch.activeScenario());
            QVERIFY(!branchLog.atOrBefore(at - 1) || branchLog.atOrBefore(at - 1)->step < at);
            // Before the branch point the branch log gives the original's samples, after it
            // the branch's own.
            QVERIFY(sameSample(seek(branchLog, at - 7).last, recordedAt(original, at - 7)));
            QVERIFY(sameSample(seek(branchLog, at).last, recordedAt(original, at)));
            for (long n : {at + 1, at + 33, 449L}) {
                const sa::Sample& branchSample =
                    branch.recorder().samples()[static_cast<std::size_t>(n - at - 1)];
                QVERIFY(sameSample(seek(branchLog, n).last, branchSample));
                QVERIFY(!sameSample(branchSample, recordedAt(original, n)));
            }
        }
    }

    void aRewoundRunDropsTheFuture() {
        const sa::Scenario s = disturbed(sa::PlantKind::Analytic, sa::ControllerKind::Smc);
        sa::Simulation sim(s);
        sa::SnapshotLog log;
        runLogged(sim, log, 500);
        const std::size_t before = log.bytes();
        sim.restore(seek(log, 230));
        log.offer(sim);
        QCOMPARE(log.snapshots().back().step, 200L);
        QVERIFY(log.bytes() < before);
        QCOMPARE(log.bytes(), summedBytes(log));
        log.dropAfter(99);
        QCOMPARE(log.size(), std::size_t{1});
        log.clear();
        QCOMPARE(log.bytes(), std::size_t{0});
        QVERIFY(log.atOrBefore(1000) == nullptr);
    }

    void memoryStaysUnderTheCap() {
        // Room for 40 snapshots; 60 s at 0.1 s would be 601.
        const sa::Scenario s = disturbed(sa::PlantKind::Analytic, sa::ControllerKind::Fsmc);
        sa::Scenario longRun = s;
        longRun.loop.duration = 60.0;
        sa::Simulation sim(longRun);
        const std::size_t one = sim.snapshot().bytes();
        sa::SnapshotLog log(0.1, 40 * one);
        std::size_t most = 0;
        log.offer(sim);
        while (!sim.finished()) {
            sim.step();
            log.offer(sim);
            most = std::max(most, log.bytes());
            if (log.bytes() != summedBytes(log)) QFAIL("bytes() is not the sum of the snapshots");
        }
        qInfo(
            "fsmc snapshot: %zu bytes; 60 s in a cap of 40: %zu snapshots, %zu bytes at most, "
            "stride %ld steps after %d thinnings",
            one, log.size(), most, log.stride(), log.thinnings());
        QVERIFY(most <= log.cap());
        QVERIFY(!log.full());
        QCOMPARE(log.stride(), 100L << log.thinnings());
        QVERIFY(log.thinnings() >= 4);  // 601 snapshots into 40 takes four halvings
        // Every step is still reachable, exactly.
        for (long n : {1L, 12'345L, 59'999L, 60'000L})
            QVERIFY2(sameSample(seek(log, n).last, recordedAt(sim, n)),
                     ("step " + std::to_string(n)).c_str());
    }

    void theDefaultCapHoldsTenMinutesOfEveryLaw() {
        // The cap's documentation: 600 s at 0.1 s of every law fits in kDefaultCapBytes.
        for (sa::ControllerKind law : sa::allControllers()) {
            for (sa::PlantKind plant : {sa::PlantKind::Analytic, sa::PlantKind::Bullet}) {
                sa::Simulation sim(disturbed(plant, law));
                runTo(sim, 10);
                const std::size_t one = sim.snapshot().bytes();
                qInfo("%-9s on %-8s: %zu bytes per snapshot",
                      std::string(sa::toString(law)).c_str(),
                      std::string(sa::toString(plant)).c_str(), one);
                QVERIFY(6001 * one <= sa::SnapshotLog::kDefaultCapBytes);
            }
        }
    }

    void aFullLogRefusesPastAChangeItCouldNotKeep() {
        const sa::Scenario s = disturbed(sa::PlantKind::Analytic, sa::ControllerKind::Smc);
        sa::Simulation sim(s);
        sa::SnapshotLog log(0.1, 3 * sim.snapshot().bytes());
        log.offer(sim);
        double k = s.control.reaching.k01;
        for (int i = 0; i < 5; ++i) {  // a change every 10 steps: more than 3 snapshots
            runLogged(sim, log, sim.stepCount() + 10);
            sa::Scenario next = sim.scenario();
            next.control.reaching.k01 = (k += 0.5);
            sim.setScenario(next);
        }
        runLogged(sim, log, 80);
        QVERIFY(log.full());
        QVERIFY(log.bytes() <= log.cap());
        // Snapshots at 0, 10, 20 fill the cap; the change seen at step 30 is not kept. The
        // log cannot tell whether step 30 already ran it, so it answers up to step 29 only.
        QCOMPARE(log.snapshots().back().step, 20L);
        QCOMPARE(log.exactUntil(), 29L);
        QVERIFY(sameSample(seek(log, 29).last, recordedAt(sim, 29)));
        QVERIFY_THROWS_EXCEPTION(std::out_of_range, (void)seek(log, 30));
    }

    void refusals() {
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, sa::SnapshotLog(0.0));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, sa::SnapshotLog(-1.0));
        sa::SnapshotLog empty;
        QVERIFY_THROWS_EXCEPTION(std::out_of_range, (void)seek(empty, 0));

        // A run that diverges: seek reaches its last step, not beyond.
        sa::Scenario s = disturbed(sa::PlantKind::Analytic, sa::ControllerKind::Smc);
        s.disturbance.amplitude = 1.0e3;
        s.loop.divergeLimit = 2.0;
        sa::Simulation sim(s);
        sa::SnapshotLog log;
        runLogged(sim, log, 20'000);
        QCOMPARE(sim.status(), sa::RunStatus::Diverged);
        const long last = sim.stepCount();
        QVERIFY(seek(log, last).diverged);
        QVERIFY_THROWS_EXCEPTION(std::out_of_range, (void)seek(log, last + 1));
    }
};

QTEST_APPLESS_MAIN(TestSnapshotLog)
#include "test_snapshot_log.moc"
