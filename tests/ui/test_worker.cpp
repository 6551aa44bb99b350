// The simulation worker on its thread, without a window: the initial state first,
// pacing at low control rates, quiet when paused, the run's duration.
#include <QElapsedTimer>
#include <QTest>
#include <array>
#include <chrono>
#include <optional>
#include <random>
#include <vector>

#include "WindowTest.h"
#include "worker/SimulationThread.h"

using namespace sa;

namespace {

// Exact-model NFTSMC on the RK4 plant: quick and reproducible.
using test::quickScenario;

// The latest of what a worker published, as received in the test's thread.
struct Received {
    explicit Received(ui::SimulationWorker* w) {
        QObject::connect(w, &ui::SimulationWorker::batchReady, &context,
                         [this](const ui::SampleBatch& b) {
                             ++batches;
                             time = b.time;
                             steps = b.steps;
                             generation = b.generation;
                             runs = int(b.runs.size());
                             if (b.reset) ++resets;
                             if (b.runs.empty()) return;
                             const ui::RunBatch& r = b.runs.front();
                             current = r.current;
                             if (!r.samples.empty()) lastSampleTime = r.samples.back().t;
                         });
    }
    QObject context;
    int batches = 0, resets = 0, runs = 0;
    Sample current;
    double time = 0.0, lastSampleTime = -1.0;
    long steps = 0;
    quint64 generation = 0;
};

// Events processed until pred holds or ms pass, without sleeping between looks.
template <class Pred>
bool spinUntil(Pred pred, int ms) {
    QElapsedTimer t;
    t.start();
    while (!pred()) {
        if (t.elapsed() > ms) return false;
        QCoreApplication::processEvents();
    }
    return true;
}

}  // namespace

class TestWorker : public QObject {
    Q_OBJECT
  private slots:
    // A run added late says once that it caught up, with the worker's own account of
    // it: a thread's CPU time cannot exceed the wall time it ran in.
    void aLateRunSaysItCaughtUp() {
        ui::SimulationThread thread(quickScenario());
        ui::SimulationWorker* w = thread.worker();
        Received got(w);
        std::vector<std::array<double, 3>> caught;  // id, wall ms, CPU ms
        QObject::connect(w, &ui::SimulationWorker::caughtUp, &got.context,
                         [&](int id, double wallMs, double cpuMs) {
                             caught.push_back({double(id), wallMs, cpuMs});
                         });
        thread.start();
        for (int i = 0; i < 300; ++i) w->requestStep();
        QTRY_COMPARE(got.steps, 300L);
        Scenario late = quickScenario();
        late.control.controller.kind = ControllerKind::Smc;
        w->addRun(late, "smc");
        QTRY_COMPARE(caught.size(), std::size_t(1));
        QTest::qWait(50);
        QCOMPARE(caught.size(), std::size_t(1));
        QVERIFY(caught[0][0] > 1.0);  // not the first run
        QVERIFY(caught[0][2] > 0.0);
        QVERIFY(caught[0][2] <= caught[0][1] + 1.0);  // CPU within wall (clock steps)
    }

    // The time a batch says its settings reached the torque comes after they were posted:
    // the end of the first control step under them.
    void appliedAfterPosted() {
        ui::SimulationThread thread(quickScenario());
        ui::SimulationWorker* w = thread.worker();
        std::optional<ui::SampleBatch::Clock::time_point> applied;
        quint64 awaited = ~quint64(0);
        long stepsThen = -1;
        QObject context;
        QObject::connect(w, &ui::SimulationWorker::batchReady, &context,
                         [&](const ui::SampleBatch& b) {
                             if (b.generation >= awaited && !applied)
                                 applied = b.appliedAt, stepsThen = b.steps;
                         });
        thread.start();
        w->setRunning(true);
        QTest::qWait(100);
        Scenario s = quickScenario();
        s.control.reaching.k01 = 7.0;
        const auto posted = ui::SampleBatch::Clock::now();
        awaited = w->submit(s);
        QTRY_VERIFY(applied.has_value());
        QVERIFY(*applied >= posted);
        QVERIFY(stepsThen > 0);
        w->setRunning(false);
    }

    void firstBatchIsTheInitialState() {
        Scenario s = quickScenario();
        s.initial.q1 = 0.25;
        s.initial.q2 = -0.5;
        ui::SimulationThread thread(s);
        Received got(thread.worker());
        thread.start();
        QTRY_COMPARE(got.batches, 1);
        QCOMPARE(got.resets, 1);
        QCOMPARE(got.time, 0.0);
        QCOMPARE(got.current.t, 0.0);
        QCOMPARE(got.current.q[0], 0.25);
        QCOMPARE(got.current.q[1], -0.5);
        // A reset after some steps publishes it again.
        thread.worker()->requestStep();
        thread.worker()->requestStep();
        QTRY_COMPARE(got.steps, 2L);
        QVERIFY(got.current.q[0] != 0.25);
        thread.worker()->requestReset();
        QTRY_COMPARE(got.resets, 2);
        QCOMPARE(got.steps, 0L);
        QCOMPARE(got.current.t, 0.0);
        QCOMPARE(got.current.q[0], 0.25);
        QCOMPARE(got.current.q[1], -0.5);
    }

    void lowRatesKeepPace_data() {
        QTest::addColumn<double>("rate");
        for (double rate : {1.0, 5.0, 6.0}) QTest::addRow("%g Hz", rate) << rate;
    }
    void lowRatesKeepPace() {
        QFETCH(double, rate);
        Scenario s = quickScenario();
        s.loop.rate = rate;
        s.loop.duration = 60.0;
        ui::SimulationThread thread(s);
        Received got(thread.worker());
        thread.start();
        QTest::qWait(50);
        thread.worker()->setRunning(true);
        QElapsedTimer wall;
        wall.start();
        QTest::qWait(2500);
        const double elapsed = wall.nsecsElapsed() * 1e-9;
        // Steps are taken (the freeze kept t at 0), never ahead of wall time. How closely
        // sim time follows wall time is the Pacer's, tested with its own clock in
        // tests/core/run/test_pacer: here wall time is the machine's, so no lower bound.
        QVERIFY2(got.time > 0.0 && got.time <= elapsed + 1e-9,
                 qPrintable(QString("sim time %1 s after %2 s of wall time at %3 Hz")
                                .arg(got.time)
                                .arg(elapsed)
                                .arg(rate)));
    }

    void pausedWorkerPublishesOnlyWhatChanged() {
        Scenario s = quickScenario();
        ui::SimulationThread thread(s);
        ui::SimulationWorker* w = thread.worker();
        Received got(w);
        thread.start();
        QTRY_COMPARE(got.batches, 1);  // t = 0 at start
        QTest::qWait(300);
        QCOMPARE(got.batches, 1);
        const int idle = got.batches;
        // A setting change while paused is published once, and then nothing.
        s.control.nftsmc.k1 *= 1.5;
        const quint64 gen = w->submit(s);
        QTRY_COMPARE(got.generation, gen);
        const int after = got.batches;
        QCOMPARE(after, idle + 1);
        QTest::qWait(500);
        QCOMPARE(got.batches, after);
        // So is a step.
        w->requestStep();
        QTRY_COMPARE(got.steps, 1L);
        const int stepped = got.batches;
        QTest::qWait(300);
        QCOMPARE(got.batches, stepped);
    }

    void runStopsAtItsDuration() {
        // As the headless run does: duration × rate steps, the last sample at duration − dt.
        Scenario s = quickScenario();
        s.loop.duration = 0.25;
        ui::SimulationThread thread(s);
        ui::SimulationWorker* w = thread.worker();
        Received got(w);
        thread.start();
        w->setSpeed(ui::SimulationWorker::kAsFastAsPossible);
        w->setRunning(true);
        QTRY_VERIFY(!w->running());
        QTest::qWait(100);
        QCOMPARE(got.steps, 250L);
        QCOMPARE(got.lastSampleTime, 0.249);
        QCOMPARE(got.time, 0.25);
        // Neither Run nor Step goes past it.
        w->setRunning(true);
        w->requestStep();
        QTest::qWait(100);
        QVERIFY(!w->running());
        QCOMPARE(got.steps, 250L);
    }

    // Reset then Run (or Step), however quickly one follows the other and whatever the
    // worker is doing meanwhile (here applying a setting): the reset comes first, so the
    // run goes from t = 0 to its stop time and stays there. It once stepped first, then
    // reset to t = 0 and stood still there.
    // A run that reached its loop.duration goes again after a reset just the same.
    void aResetAskedFirstComesFirst_data() {
        QTest::addColumn<bool>("run");
        QTest::addColumn<bool>("toTheEnd");
        QTest::addRow("then Run") << true << false;
        QTest::addRow("then Step") << false << false;
        QTest::addRow("then Run, at the run's end") << true << true;
        QTest::addRow("then Step, at the run's end") << false << true;
    }
    void aResetAskedFirstComesFirst() {
        QFETCH(bool, run);
        QFETCH(bool, toTheEnd);
        Scenario s = quickScenario();
        if (toTheEnd) s.loop.duration = 0.05;
        ui::SimulationThread thread(s);
        ui::SimulationWorker* w = thread.worker();
        Received got(w);
        thread.start();
        QTRY_COMPARE(got.batches, 1);
        w->setSpeed(ui::SimulationWorker::kAsFastAsPossible);
        if (!toTheEnd) w->setStopTime(0.05);
        const long steps = run ? 50 : 1;
        std::mt19937 random(7);
        std::uniform_int_distribution<int> pause(0, 400);  // µs between setting and reset
        for (int i = 0; i < 3000; ++i) {
            s.control.nftsmc.k1 = i % 2 ? 1.0 : 2.0;  // the worker is busy applying it
            w->submit(s);
            const auto until =
                std::chrono::steady_clock::now() + std::chrono::microseconds(pause(random));
            while (std::chrono::steady_clock::now() < until) {
            }
            const int resets = got.resets;
            w->requestReset();
            if (run)
                w->setRunning(true);
            else
                w->requestStep();
            // The reset's batch in and the steps after it; qWaitFor's 10 ms naps between
            // looks would make this slow.
            (void)spinUntil([&] { return got.resets > resets && got.steps == steps; }, 10000);
            QVERIFY2(
                got.resets > resets && got.steps == steps && got.time == steps * 0.001,
                qPrintable(
                    QString("round %1: %2 steps, t = %3 s").arg(i).arg(got.steps).arg(got.time)));
        }
    }
};

QTEST_MAIN(TestWorker)
#include "test_worker.moc"
