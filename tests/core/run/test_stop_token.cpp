// The stop token the long loops take: a run, a sweep and a tuning stop at their next
// step once it is set, keep what was whole, and say why (a signal or a Cancel).
#include <QTest>

#include <csignal>

#include "run/Runner.h"
#include "run/StopToken.h"
#include "run/Sweep.h"
#include "tune/Tuner.h"

using namespace sa;

namespace {

Scenario shortRun() {
    Scenario s;
    s.plant.kind = PlantKind::Analytic;
    s.loop.duration = 0.5;
    return s;
}

SweepPlan smallPlan() {
    SweepPlan plan;
    plan.base = shortRun();
    plan.grid = {{*findScenarioField("uncertainty.percent"), -10.0, 10.0, 5}};
    plan.controllers = {ControllerKind::Smc, ControllerKind::Ctc};
    return plan;
}

}  // namespace

class TestStopToken : public QObject {
    Q_OBJECT
  private slots:
    void theFirstReasonStays() {
        StopToken t;
        QVERIFY(!t.requested());
        QVERIFY(t.request(SIGTERM));
        QVERIFY(!t.request());
        QCOMPARE(t.reason(), int(SIGTERM));
        QVERIFY(!StopToken::none().requested());
    }

    // Asked after step 100, the run takes no step more.
    void aRunStopsAtItsNextStep() {
        StopToken t;
        long seen = 0;
        const RunResult r = simulate(
            shortRun(),
            [&](const Sample&) {
                if (++seen == 100) t.request();
            },
            t);
        QCOMPARE(r.steps, 100L);
        QVERIFY(r.totalSteps > 100);
        QCOMPARE(r.interruptedBy, StopToken::kCancelled);
        QVERIFY2(r.message.rfind("cancelled at t = ", 0) == 0, r.message.c_str());
        const RunResult whole = simulate(shortRun());
        QCOMPARE(whole.interruptedBy, 0);
        QCOMPARE(whole.steps, whole.totalSteps);
    }

    // The chunks handed on before the request are all there is; the one it cut is dropped.
    void aSweepKeepsOnlyWholeChunks() {
        const SweepPlan plan = smallPlan();
        StopToken t;
        std::size_t handed = 0;
        const std::size_t done = runSweep(
            plan, 0, plan.runCount(), 1, t,
            [&](std::span<const SweepRun> chunk) {
                handed += chunk.size();
                t.request();
            },
            4);
        QCOMPARE(done, std::size_t(4));
        QCOMPARE(handed, std::size_t(4));
        StopToken before;
        before.request();
        QCOMPARE(runSweep(plan, 0, plan.runCount(), 1, before,
                          [](std::span<const SweepRun>) { QFAIL("no chunk after a stop"); }),
                 std::size_t(0));
    }

    // A Cancel marks the tuning stopped, a signal interrupted: the commands tell them apart.
    void aTuningSaysWhyItStopped() {
        const Scenario s = shortRun();
        TuneSettings settings;
        settings.evaluations = 20;
        settings.jobs = 1;
        StopToken cancel;
        cancel.request();
        const TuneResult c = tune(ControllerKind::Smc, {&s, 1}, settings, {}, cancel);
        QVERIFY(c.stopped);
        QCOMPARE(c.interruptedBy, 0);
        QVERIFY(c.evaluations.empty());
        StopToken signal;
        std::size_t seen = 0;
        const TuneResult i = tune(
            ControllerKind::Smc, {&s, 1}, settings,
            [&](const PointEvaluation&, const PointEvaluation&) {
                if (++seen == 3) signal.request(SIGINT);
            },
            signal);
        QVERIFY(!i.stopped);
        QCOMPARE(i.interruptedBy, int(SIGINT));
        QCOMPARE(i.evaluations.size(), std::size_t(3));
    }
};

QTEST_GUILESS_MAIN(TestStopToken)
#include "test_stop_token.moc"
