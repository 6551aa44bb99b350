// The real-time pacing of the window's loop, against a fake clock: sim time follows
// wall time × speed within one control period over the whole rate range, a speed
// change re-anchors, and a stall re-syncs instead of catching up.
#include <QTest>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "run/Pacer.h"

using sa::Pacer;

namespace {

// A loop that takes every step the pacer says is due, woken at the wall times a
// fake clock hands out.
struct FakeLoop {
    FakeLoop(double period, double factor) : dt(period), speed(factor) {}

    double dt;
    double speed;
    Pacer pacer;
    double wall = 100.0;  // any origin: the pacer reads only differences
    long steps = 0;
    long maxDue = 0;

    [[nodiscard]] double sim() const { return double(steps) * dt; }
    long tick() {
        const long n = pacer.due(wall, sim(), dt, speed);
        steps += n;
        maxDue = std::max(maxDue, n);
        return n;
    }
};

// The gaps between the worker's ticks on a busy machine: mostly its 1 ms timer,
// now and then a late wake-up of up to 40 ms. Deterministic.
struct TickGaps {
    std::uint32_t state = 12345;
    double next() {
        state = state * 1664525u + 1013904223u;
        const std::uint32_t r = state >> 24;  // 0 … 255
        if (r < 8) return 0.040;
        if (r < 40) return 0.001 + 0.017 * double(r - 8) / 32.0;
        return 0.001;
    }
};

// Wall time the test runs the loop for: a few seconds, and at least three control periods.
double spanFor(double dt, double speed) {
    return std::max(3.0, 3.0 * dt / speed);
}

void addRows() {
    QTest::addColumn<double>("rate");
    QTest::addColumn<double>("speed");
    for (double rate : {1.0, 5.0, 6.0, 1e3, 1e5})
        for (double speed : {0.1, 0.25, 1.0, 2.0, 10.0})
            QTest::addRow("%g Hz at %g×", rate, speed) << rate << speed;
}

}  // namespace

class TestPacer : public QObject {
    Q_OBJECT
  private slots:
    void simTimeFollowsWallTimesSpeed_data() { addRows(); }
    void simTimeFollowsWallTimesSpeed() {
        QFETCH(double, rate);
        QFETCH(double, speed);
        FakeLoop loop(1.0 / rate, speed);
        TickGaps gaps;
        const double start = loop.wall;
        const double span = spanFor(loop.dt, speed);
        double worst = 0.0;
        loop.tick();
        while (loop.wall - start < span) {
            loop.wall += gaps.next();
            loop.tick();
            const double target = speed * (loop.wall - start);
            worst = std::max(worst, std::abs(target - loop.sim()));
        }
        QVERIFY2(worst <= loop.dt * (1.0 + 1e-9),
                 qPrintable(QString("sim time strayed %1 s from wall × speed (period %2 s)")
                                .arg(worst)
                                .arg(loop.dt)));
        QCOMPARE(loop.pacer.stalls(), 0L);
        QVERIFY(loop.steps >= long(std::floor(speed * span / loop.dt)) - 1);
    }

    void stallResyncsInsteadOfCatchingUp_data() { addRows(); }
    void stallResyncsInsteadOfCatchingUp() {
        QFETCH(double, rate);
        QFETCH(double, speed);
        FakeLoop loop(1.0 / rate, speed);
        const double span = spanFor(loop.dt, speed);
        loop.tick();
        for (const double end = loop.wall + span; loop.wall < end;) {
            loop.wall += 1e-3;
            loop.tick();
        }
        // No tick for 2 s, and for at least two control periods of wall time.
        loop.wall += std::max(2.0, 2.0 * loop.dt / speed);
        const double simBefore = loop.sim();
        QCOMPARE(loop.tick(), 0L);  // no burst of the missed steps
        QCOMPARE(loop.pacer.stalls(), 1L);
        const double resumed = loop.wall;
        for (const double end = loop.wall + span; loop.wall < end;) {
            loop.wall += 1e-3;
            loop.tick();
            const double target = simBefore + speed * (loop.wall - resumed);
            QVERIFY2(std::abs(target - loop.sim()) <= loop.dt * (1.0 + 1e-9),
                     qPrintable(QString("at wall %1 s after the stall: sim %2 s, expected %3 s")
                                    .arg(loop.wall - resumed)
                                    .arg(loop.sim())
                                    .arg(target)));
        }
        QCOMPARE(loop.pacer.stalls(), 1L);
    }

    void aLoopTooSlowForItsRateFallsBehindWithoutBursts() {
        // 100 kHz at 10× asks for a million steps per wall second; this loop manages
        // 500 per 1 ms tick. It re-syncs now and then, and is never asked for more
        // than the stall allowance at once.
        FakeLoop loop(1e-5, 10.0);
        loop.tick();
        long taken = 0;
        for (int i = 0; i < 3000; ++i) {
            loop.wall += 1e-3;
            const long due = loop.pacer.due(loop.wall, loop.sim(), loop.dt, loop.speed);
            QVERIFY(due <= long(loop.speed * Pacer::kStallSeconds / loop.dt) + 2);
            const long n = std::min(due, 500L);
            loop.steps += n;
            taken += n;
        }
        QVERIFY(loop.pacer.stalls() > 0);
        QVERIFY(taken > 3000L * 400);  // it still runs at (nearly) what the loop manages
    }

    void speedChangeReanchors() {
        FakeLoop loop(1e-3, 1.0);
        loop.tick();
        for (int i = 0; i < 1000; ++i) loop.wall += 1e-3, loop.tick();
        // The first tick at the new speed anchors it where the loop stands.
        loop.speed = 5.0;
        loop.wall += 1e-3;
        QCOMPARE(loop.tick(), 0L);
        const double simAt = loop.sim(), wallAt = loop.wall;
        for (int i = 0; i < 1000; ++i) {
            loop.wall += 1e-3;
            loop.tick();
            QVERIFY(std::abs(simAt + 5.0 * (loop.wall - wallAt) - loop.sim()) <= loop.dt + 1e-12);
        }
        QCOMPARE(loop.pacer.stalls(), 0L);
    }

    void restartForgetsThePace() {
        FakeLoop loop(1e-3, 1.0);
        loop.tick();
        loop.wall += 0.05;
        QVERIFY(loop.tick() > 0);
        // Paused for a minute: a restart starts from the present, with nothing due.
        loop.pacer.restart();
        loop.wall += 60.0;
        QCOMPARE(loop.tick(), 0L);
        QCOMPARE(loop.pacer.stalls(), 0L);
    }

    void asFastAsPossibleIsUnbounded() {
        Pacer p;
        QCOMPARE(p.due(0.0, 0.0, 1e-3, Pacer::kAsFastAsPossible), Pacer::kUnbounded);
        QCOMPARE(p.due(1.0, 5.0, 1e-3, Pacer::kAsFastAsPossible), Pacer::kUnbounded);
    }
};

QTEST_APPLESS_MAIN(TestPacer)
#include "test_pacer.moc"
