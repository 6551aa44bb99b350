// The "real arm" between the law and the plant, each piece against an answer of its own:
// the sensor's noise has the standard deviation asked for, its quantization steps are
// 2π/counts, a delay of N shifts the measured series by exactly N periods; the actuator's
// step response is 1 − e^(−t/T) at the samples and its mean over a period the exact
// integral; an impulse's integral is its area, a step starts at its time, the noise
// disturbance has its σ and its correlation; the payload arrives at its time; the same seed
// gives the same run; snapshots carry it all; the defaults leave the loop as it was.
#include <QTest>

#include <cmath>
#include <numbers>
#include <vector>

#include "RunCompare.h"
#include "Tolerance.h"
#include "math/Random.h"
#include "run/Sweep.h"
#include "sim/Actuator.h"
#include "sim/Disturbance.h"
#include "sim/Sensor.h"

namespace {

using namespace sa::test;
constexpr double kPi = std::numbers::pi;

std::vector<sa::Sample> run(const sa::Scenario& s) {
    sa::Simulation sim(s);
    sim.runToEnd();
    return sim.recorder().samples();
}

sa::Scenario analytic(double duration) {
    sa::Scenario s;
    s.plant.kind = sa::PlantKind::Analytic;
    s.loop.duration = duration;
    return s;
}

}  // namespace

class TestRealArm : public QObject {
    Q_OBJECT
  private slots:
    void defaultsMeasureTheTrueStateAndApplyTheCommand() {
        sa::Scenario s = analytic(2.0);
        for (const sa::Sample& x : run(s)) {
            QCOMPARE(x.qMeas, x.q);
            QCOMPARE(x.dqMeas, x.dq);
            QCOMPARE(x.tauApplied, x.tau);
        }
    }

    void noiseHasItsStandardDeviation() {
        sa::Scenario s = analytic(20.0);
        s.sensor.noise = 1e-3;
        s.sensor.seed = 11;
        const std::vector<sa::Sample> v = run(s);
        double sum = 0.0, sum2 = 0.0;
        for (const sa::Sample& x : v)
            for (int j = 0; j < 2; ++j) {
                const double d = x.qMeas[j] - x.q[j];
                sum += d;
                sum2 += d * d;
            }
        const double n = 2.0 * static_cast<double>(v.size());  // 40,000 draws
        const double sd = std::sqrt(sum2 / n);
        // The sample deviation of n normal draws has standard error σ/√(2n): within 4 of them.
        SA_COMPARE_NEAR(sd, 1e-3, 4.0 * 1e-3 / std::sqrt(2.0 * n));
        SA_COMPARE_NEAR(sum / n, 0.0, 4.0 * 1e-3 / std::sqrt(n));
    }

    void quantizationStepsAre2PiOverCounts() {
        sa::Scenario s = analytic(2.0);
        s.sensor.resolution = 4096;
        const double step = 2.0 * kPi / 4096;
        int distinct = 0;
        for (const sa::Sample& x : run(s))
            for (int j = 0; j < 2; ++j) {
                const double counts = x.qMeas[j] / step;
                QVERIFY2(std::abs(counts - std::round(counts)) < 1e-9, "not a whole count");
                QVERIFY(std::abs(x.qMeas[j] - x.q[j]) <= 0.5 * step * (1.0 + 1e-12));
                distinct += x.qMeas[j] != x.q[j];
            }
        QVERIFY(distinct > 0);
    }

    void aDelayOfNShiftsTheMeasuredSeriesByNPeriods_data() {
        QTest::addColumn<int>("delay");
        QTest::addColumn<int>("velocity");
        for (int n : {1, 3, 10})
            for (auto v : {sa::VelocitySource::Exact, sa::VelocitySource::Difference}) {
                const std::string name = std::to_string(n) + " " + std::string(sa::toString(v));
                QTest::newRow(name.c_str()) << n << static_cast<int>(v);
            }
    }
    void aDelayOfNShiftsTheMeasuredSeriesByNPeriods() {
        QFETCH(int, delay);
        QFETCH(int, velocity);
        sa::Scenario s = analytic(1.0);
        s.sensor.delay = delay;
        s.sensor.velocity = static_cast<sa::VelocitySource>(velocity);
        const std::vector<sa::Sample> v = run(s);
        const double dt = 1.0 / s.loop.rate;
        for (std::size_t k = static_cast<std::size_t>(delay); k < v.size(); ++k) {
            const sa::Sample& late = v[k];
            const sa::Sample& then = v[k - static_cast<std::size_t>(delay)];
            QCOMPARE(late.qMeas, then.q);  // the true angle N periods before, to the bit
            if (velocity == static_cast<int>(sa::VelocitySource::Exact)) {
                QCOMPARE(late.dqMeas, then.dq);
            } else if (k > static_cast<std::size_t>(delay)) {
                const sa::Sample& before = v[k - static_cast<std::size_t>(delay) - 1];
                for (int j = 0; j < 2; ++j)
                    QCOMPARE(late.dqMeas[j], (then.q[j] - before.q[j]) * (1.0 / dt));
            }
        }
        // Before the first reading arrives the law sees the initial pose.
        for (int k = 0; k < delay; ++k) {
            QCOMPARE(v[static_cast<std::size_t>(k)].qMeas[0], s.initial.q1);
            QCOMPARE(v[static_cast<std::size_t>(k)].qMeas[1], s.initial.q2);
        }
    }

    void filteredVelocityIsTheLowPassOfTheDifference() {
        // A ramp q = w t read at dt: the difference is w from the first step on (after the
        // initial 0), and the exact first-order filter of a step gives w (1 − e^(−2π f k dt)).
        sa::SensorParams p;
        p.velocity = sa::VelocitySource::Filtered;
        p.velocityCutoff = 20.0;
        const double dt = 1e-3, w = 0.7;
        sa::Sensor sensor;
        sensor.reset(p, dt, sa::ArmState{});
        for (int k = 1; k <= 200; ++k) {
            const sa::ArmState x{sa::Vec2(w * k * dt, -w * k * dt), sa::Vec2(w, -w)};
            const sa::ArmState m = sensor.measure(x);
            const double want = w * -std::expm1(-2.0 * kPi * p.velocityCutoff * k * dt);
            SA_COMPARE_NEAR(m.dq(0), want, 1e-12);
            SA_COMPARE_NEAR(m.dq(1), -want, 1e-12);
        }
    }

    void actuatorStepResponseIsOneMinusExp() {
        // Exact zero-order-hold solution of T ȧ = u − a: at the samples a = 1 − e^(−t/T), and
        // the mean over [t, t + h] is the integral of that curve over h.
        const double T = 5e-3, h = 1e-3;
        sa::Actuator a;
        a.reset({.timeConstant = T});
        for (int k = 0; k < 50; ++k) {
            const double t = k * h;
            SA_COMPARE_NEAR(a.output()(0), -std::expm1(-t / T), 1e-15);
            const sa::Vec2 mean = a.apply(sa::Vec2(1.0, -2.0), h);
            const double integral = h - T * (std::exp(-t / T) - std::exp(-(t + h) / T));
            SA_COMPARE_NEAR(mean(0), integral / h, 1e-14);
            SA_COMPARE_NEAR(mean(1), -2.0 * integral / h, 2e-14);
        }
    }

    void rateLimitRampsAtItsRate() {
        // T = 0, r = 100 N·m/s, a step to 1: a ramp of 0.1 per 1 ms period, reached after 10;
        // with T = 5 ms the ramp lasts until u − a = rT = 0.5, then the exponential takes over.
        const double h = 1e-3;
        sa::Actuator a;
        a.reset({.rateLimit = 100.0});
        for (int k = 1; k <= 12; ++k) {
            const sa::Vec2 mean = a.apply(sa::Vec2(1.0, 1.0), h);
            SA_COMPARE_NEAR(a.output()(0), std::min(0.1 * k, 1.0), 1e-14);
            if (k <= 10) SA_COMPARE_NEAR(mean(0), 0.1 * k - 0.05, 1e-14);
        }
        const double T = 5e-3;
        a.reset({.timeConstant = T, .rateLimit = 100.0});
        for (int k = 1; k <= 30; ++k) {
            a.apply(sa::Vec2(1.0, 1.0), h);
            const double t = k * h;  // ramp until t = 5 ms, then 1 − 0.5 e^(−(t − 5 ms)/T)
            const double want = t <= 5e-3 ? 100.0 * t : 1.0 - 0.5 * std::exp(-(t - 5e-3) / T);
            SA_COMPARE_NEAR(a.output()(0), want, 1e-13);
        }
    }

    void bothJointsAtOnceAreActuatorPeriodJointByJoint() {
        // The drive steps both joints together, picking per joint between the decay alone and
        // the rate limit held all period; actuatorPeriod solves one joint exactly with
        // branches. Over commands that jump between the regimes (and leave the limit within a
        // period now and then) they must agree to the bit, output and mean.
        const double h = 1e-3;
        for (const sa::ActuatorParams p :
             {sa::ActuatorParams{.timeConstant = 5e-3, .rateLimit = 2000.0},
              sa::ActuatorParams{.timeConstant = 5e-3},
              sa::ActuatorParams{.timeConstant = 0.05, .rateLimit = 100.0},
              sa::ActuatorParams{.rateLimit = 300.0}}) {
            sa::Actuator a;
            a.reset(p);
            sa::Vec2 ref = sa::Vec2::Zero();  // the output, joint by joint
            sa::Random noise(7, 3);
            int regimes[3] = {0, 0, 0};  // free, limited all period, leaving the limit
            for (int k = 0; k < 4000; ++k) {
                const sa::Vec2 u(25.0 * noise.normal(), 3.0 * std::sin(0.01 * k) + noise.normal());
                const sa::Vec2 mean = a.apply(u, h);
                for (int j = 0; j < 2; ++j) {
                    const double d = std::abs(u(j) - ref(j)), bound = p.rateLimit * p.timeConstant;
                    const bool free = p.timeConstant > 0.0 && (p.rateLimit == 0.0 || d <= bound);
                    const bool held = !free && (d - bound) / p.rateLimit >= h;
                    ++regimes[free ? 0 : (held ? 1 : 2)];
                    sa::ActuatorPeriod want = sa::actuatorPeriod(p, ref(j), u(j), h);
                    if (free) {
                        // The decay alone keeps its factors of h, (T/h)(1 − e^(−h/T)) and
                        // 1 − e^(−h/T): the same solution rounded otherwise.
                        const double m = -std::expm1(-h / p.timeConstant);
                        const double dj = u(j) - ref(j);
                        SA_COMPARE_NEAR(mean(j), want.mean, 1e-13);
                        SA_COMPARE_NEAR(a.output()(j), want.end, 1e-13);
                        want = {u(j) - dj * (1.0 - m), u(j) - dj * (p.timeConstant * m / h)};
                    }
                    QVERIFY2(mean(j) == want.mean && a.output()(j) == want.end,
                             qPrintable(QString("joint %1, step %2: (%3, %4), want (%5, %6)")
                                            .arg(j + 1)
                                            .arg(k)
                                            .arg(a.output()(j), 0, 'g', 17)
                                            .arg(mean(j), 0, 'g', 17)
                                            .arg(want.end, 0, 'g', 17)
                                            .arg(want.mean, 0, 'g', 17)));
                    ref(j) = want.end;
                }
            }
            if (p.rateLimit > 0.0) QVERIFY(regimes[1] > 100);
            if (p.timeConstant > 0.0) QVERIFY(regimes[0] > 100);
        }
    }

    void appliedTorqueIsTheActuatorsInTheLoop() {
        sa::Scenario s = analytic(0.5);
        s.actuator.timeConstant = 5e-3;
        const std::vector<sa::Sample> v = run(s);
        sa::Actuator a;
        a.reset(s.actuator);
        for (const sa::Sample& x : v) {
            const sa::Vec2 mean = a.apply(sa::Vec2(x.tau[0], x.tau[1]), 1e-3);
            QCOMPARE(x.tauApplied[0], mean(0));
            QCOMPARE(x.tauApplied[1], mean(1));
        }
    }

    void anImpulsesIntegralIsItsArea_data() {
        QTest::addColumn<double>("start");
        QTest::addColumn<double>("width");
        QTest::newRow("narrower than a period, inside one") << 0.1003 << 4e-4;
        QTest::newRow("narrower, across an edge") << 0.1008 << 4e-4;
        QTest::newRow("many periods, off the grid") << 0.25037 << 0.0213;
    }
    void anImpulsesIntegralIsItsArea() {
        QFETCH(double, start);
        QFETCH(double, width);
        sa::DisturbanceParams p;
        p.kind = sa::DisturbanceKind::Impulse;
        p.start = start;
        p.width = width;
        p.area = 0.37;
        const double dt = 1e-3;
        double integral = 0.0;
        for (int k = 0; k < 1000; ++k) integral += sa::disturbance(p, k * dt, dt)(0) * dt;
        SA_COMPARE_NEAR(integral, 0.37, 1e-13);
    }

    void aStepStartsAtItsTime() {
        sa::Scenario s = analytic(1.0);
        s.disturbance.kind = sa::DisturbanceKind::Step;
        s.disturbance.start = 0.3004;  // 40 % into the period from 0.300 s
        s.disturbance.level = 2.0;
        const std::vector<sa::Sample> v = run(s);
        for (std::size_t k = 0; k < v.size(); ++k) {
            const double want = k < 300 ? 0.0 : k == 300 ? 2.0 * 0.6 : 2.0;
            SA_COMPARE_NEAR(v[k].dist[0], want, 1e-12);
            QCOMPARE(v[k].dist[1], v[k].dist[0]);
        }
    }

    void noiseDisturbanceHasItsDeviationAndCorrelation() {
        sa::DisturbanceParams p;
        p.kind = sa::DisturbanceKind::Noise;
        p.sigma = 0.5;
        p.bandwidth = 10.0;
        const double dt = 1e-3;
        sa::DisturbanceSource src;
        src.reset(p, dt);
        const int n = 400000;
        double s2 = 0.0, lag = 0.0, prev = 0.0, cross = 0.0;
        for (int k = 0; k < n; ++k) {
            const sa::Vec2 d = src.next(p, k * dt, dt);
            s2 += d(0) * d(0);
            cross += d(0) * d(1);
            if (k > 0) lag += d(0) * prev;
            prev = d(0);
        }
        const double phi = std::exp(-2.0 * kPi * p.bandwidth * dt);
        // Samples of an AR(1) process of coefficient φ are correlated: n_eff = n (1 − φ)/(1 + φ).
        const double nEff = n * (1.0 - phi) / (1.0 + phi);
        SA_COMPARE_NEAR(std::sqrt(s2 / n), 0.5, 4.0 * 0.5 / std::sqrt(2.0 * nEff));
        SA_COMPARE_NEAR(lag / s2, phi, 4.0 * std::sqrt((1.0 - phi * phi) / nEff));
        SA_COMPARE_NEAR(cross / s2, 0.0, 4.0 / std::sqrt(nEff));  // the joints independent
    }

    void theSameSeedGivesTheSameRun() {
        sa::Scenario s = analytic(1.0);
        s.sensor.noise = 2e-4;
        s.disturbance.kind = sa::DisturbanceKind::Noise;
        const std::vector<sa::Sample> a = run(s), b = run(s);
        QCOMPARE(firstDifference(a, b), -1L);
        sa::Scenario other = s;
        other.sensor.seed = 2;
        QVERIFY(firstDifference(a, run(other)) == 0);  // the first reading differs already
        other = s;
        other.disturbance.seed = 2;
        QVERIFY(firstDifference(a, run(other)) == 0);
    }

    void thePayloadArrivesAtItsTime() {
        sa::Scenario s = analytic(1.0);
        s.event.time = 0.5;
        s.event.payload = 0.5;
        QCOMPARE(sa::plantArmAt(s, 0.4999).m2, 1.1);
        QCOMPARE(sa::plantArmAt(s, 0.5).m2, 1.1 + 0.5);
        const std::vector<sa::Sample> with = run(s), without = run(analytic(1.0));
        // Identical through the step at 0.499 s (its state is that of 0.499 s), then not.
        QCOMPARE(firstDifference(with, without), 501L);
    }

    void snapshotsCarryTheRealArm() {
        sa::Scenario s = analytic(2.0);
        s.plant.kind = sa::PlantKind::Bullet;
        s.sensor.noise = 1e-4;
        s.sensor.resolution = 4096;
        s.sensor.delay = 2;
        s.sensor.velocity = sa::VelocitySource::Filtered;
        s.actuator.timeConstant = 5e-3;
        s.actuator.rateLimit = 2000.0;
        s.friction.viscous = 0.1;
        s.friction.coulomb = 0.2;
        s.disturbance.kind = sa::DisturbanceKind::Noise;
        s.event.time = 1.2;
        s.event.payload = 0.3;
        sa::Simulation a(s);
        runTo(a, 1000);
        const sa::Snapshot snap = a.snapshot();
        runTo(a, 1600);
        const std::vector<sa::Sample> original(a.recorder().samples().begin() + 1000,
                                               a.recorder().samples().end());
        sa::Simulation b(snap);
        runTo(b, 1600);
        QCOMPARE(firstDifference(b.recorder().samples(), original), -1L);
    }

    void sweepPointsHaveNoiseOfTheirOwn() {
        sa::SweepPlan plan;
        // Run r is point r / controllers with controller r % controllers (run/Sweep.h).
        const auto scenarioOf = [&plan](std::size_t r) {
            const std::size_t n = plan.controllers.size();
            return plan.scenarioWith(plan.values(r / n), plan.controllers[r % n]);
        };
        plan.base.sensor.noise = 1e-4;
        plan.controllers = {sa::ControllerKind::Smc, sa::ControllerKind::Ctc};
        plan.grid.push_back({*sa::findScenarioField("uncertainty.percent"), 0.0, 10.0, 3});
        const sa::Scenario a = scenarioOf(0), b = scenarioOf(1), c = scenarioOf(2);
        QCOMPARE(a.sensor.seed, b.sensor.seed);  // two controllers at one point: the same noise
        QVERIFY(a.sensor.seed != c.sensor.seed);
        QVERIFY(a.disturbance.seed != c.disturbance.seed);
        QCOMPARE(scenarioOf(2).sensor.seed, c.sensor.seed);  // a function of the point
        // A sweep that varies a seed runs the seeds it names.
        plan.grid = {{*sa::findScenarioField("sensor.seed"), 5.0, 7.0, 3}};
        QCOMPARE(scenarioOf(0).sensor.seed, 5);
        QCOMPARE(scenarioOf(4).sensor.seed, 7);
    }
};

QTEST_APPLESS_MAIN(TestRealArm)
#include "test_real_arm.moc"
