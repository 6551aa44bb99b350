// Metrics against hand-computed values on synthetic samples.
#include <QTest>

#include <cmath>

#include "Tolerance.h"
#include "sim/Metrics.h"

namespace {

sa::Sample sample(double t, double e1, double tau1, double e2 = 0.0, double tau2 = 0.0) {
    sa::Sample s;
    s.t = t;
    s.e = {e1, e2};
    s.tau = {tau1, tau2};
    s.tauApplied = s.tau;
    return s;
}

}  // namespace

class TestMetrics : public QObject {
    Q_OBJECT
  private slots:
    void handComputed() {
        // Window 1 s, tolerance 0.5 rad, dt = 0.5 s:
        //   t    = 0, 0.5, 1, 1.5
        //   e1   = 1, -2,  2, 0.25
        //   tau1 = 0,  2, -1, 3
        sa::Metrics m(1.0, 0.5);
        const double dt = 0.5;
        m.add(sample(0.0, 1.0, 0.0, 0.0, 4.0), dt);
        m.add(sample(0.5, -2.0, 2.0, 0.0, 4.0), dt);
        m.add(sample(1.0, 2.0, -1.0, 0.0, 4.0), dt);
        m.add(sample(1.5, 0.25, 3.0, 0.0, 4.0), dt);
        QCOMPARE(m.samples(), 4L);
        const auto j = m.joints();
        // sqrt((1 + 4 + 4 + 1/16) / 4)
        SA_COMPARE_NEAR(j[0].rmsError, std::sqrt(9.0625 / 4.0), 1e-15);
        QCOMPARE(j[0].maxErrorAfter.value(), 2.0);  // max over t ≥ 1 of |e| = max(2, 0.25)
        QCOMPARE(j[0].settlingTime.value(), 1.0);   // last |e| > 0.5 at t = 1
        // The steady RMS over t ≥ 1 s only: sqrt((4 + 1/16) / 2).
        SA_COMPARE_NEAR(j[0].steadyRms.value(), std::sqrt(4.0625 / 2.0), 1e-15);
        SA_COMPARE_NEAR(j[0].iae, (1.0 + 2.0 + 2.0 + 0.25) * dt, 1e-15);
        // Total variation |2−0| + |−1−2| + |3+1| = 9 over 2 s.
        SA_COMPARE_NEAR(j[0].chattering, 4.5, 1e-15);
        // ∫τ² dt with the torque held: (0 + 4 + 1 + 9) × 0.5.
        SA_COMPARE_NEAR(j[0].torqueEnergy, 7.0, 1e-15);
        QCOMPARE(j[0].maxTorque, 3.0);
        // Joint 2: no error ever, constant torque 4.
        QCOMPARE(j[1].rmsError, 0.0);
        QCOMPARE(j[1].settlingTime.value(), 0.0);
        QCOMPARE(j[1].maxErrorAfter.value(), 0.0);
        QCOMPARE(j[1].chattering, 0.0);
        SA_COMPARE_NEAR(j[1].torqueEnergy, 16.0 * 2.0, 1e-15);
        QCOMPARE(j[1].maxTorque, 4.0);
    }

    void rmsOfALongSequence() {
        // e_k = k for k = 1..n: mean e² = (n + 1)(2n + 1) / 6.
        const int n = 1000;
        sa::Metrics m;
        for (int k = 1; k <= n; ++k) m.add(sample(k * 1e-3, -k, 0.0, 0.5 * k, 0.0), 1e-3);
        const double expected = std::sqrt((n + 1.0) * (2.0 * n + 1.0) / 6.0);
        const auto j = m.joints();
        SA_COMPARE_NEAR(j[0].rmsError, expected, 1e-12 * expected);
        SA_COMPARE_NEAR(j[1].rmsError, 0.5 * expected, 1e-12 * expected);
    }

    void chatteringOfASquareTorque() {
        // τ alternates ±1 every step for 1 s at 1 kHz: 999 jumps of 2 N·m in 1 s.
        sa::Metrics m;
        for (int k = 0; k < 1000; ++k) m.add(sample(k * 1e-3, 0.0, k % 2 ? 1.0 : -1.0), 1e-3);
        SA_COMPARE_NEAR(m.joints()[0].chattering, 2.0 * 999 / 1.0, 1e-9);
        SA_COMPARE_NEAR(m.joints()[0].torqueEnergy, 1.0, 1e-12);
    }

    void effortIsOfTheAppliedTorque() {
        // The command and what the drive applied differ: every effort figure is the applied's.
        sa::Metrics m;
        sa::Sample s;
        for (int k = 0; k < 4; ++k) {
            s.t = k * 0.5;
            s.tau = {100.0 * (k % 2), 0.0};
            s.tauApplied = {1.0 + k, 0.0};
            m.add(s, 0.5);
        }
        const auto j = m.joints();
        QCOMPARE(j[0].maxTorque, 4.0);
        SA_COMPARE_NEAR(j[0].torqueEnergy, (1.0 + 4.0 + 9.0 + 16.0) * 0.5, 1e-15);
        SA_COMPARE_NEAR(j[0].chattering, 3.0 / 2.0, 1e-15);
    }

    void noLateErrorBeforeTheWindow() {
        // Every sample before the settle window: the late error does not exist (a 0
        // would read as perfect tracking); the settling time does.
        sa::Metrics m(5.0, 0.01);
        sa::Sample s;
        for (int i = 0; i < 4000; ++i) {
            s.t = 1e-3 * i;
            s.e = {0.3, -0.2};
            m.add(s, 1e-3);
        }
        QVERIFY(!m.joints()[0].maxErrorAfter.has_value());
        QVERIFY(!m.joints()[1].maxErrorAfter.has_value());
        QVERIFY(!m.joints()[0].steadyRms.has_value());
        QVERIFY(m.joints()[0].settlingTime.has_value());
        s.t = 5.0;  // the first sample in the window
        m.add(s, 1e-3);
        QCOMPARE(m.joints()[0].maxErrorAfter.value(), 0.3);
        QVERIFY(!sa::Metrics().joints()[0].maxErrorAfter.has_value());  // nothing measured
    }

    void settlingTimeOfADecay() {
        // e = exp(−t) leaves the 0.01 band for good at t = ln 100, sampled at 1 kHz.
        sa::Metrics m(5.0, 0.01);
        const double dt = 1e-3;
        for (int k = 0; k < 10000; ++k) {
            const double t = k * dt;
            m.add(sample(t, std::exp(-t), 0.0), dt);
        }
        const double last = std::floor(std::log(100.0) / dt) * dt;  // last sample above 0.01
        SA_COMPARE_NEAR(m.joints()[0].settlingTime.value(), last, 1e-12);
        SA_COMPARE_NEAR(m.joints()[0].maxErrorAfter.value(), std::exp(-5.0), 1e-15);
    }

    void iaeAndItaeHandComputed() {
        // The same four samples as handComputed, dt = 0.5 s: |e1| = 1, 2, 2, 0.25 at
        // t = 0, 0.5, 1, 1.5. IAE = Σ|e| dt, ITAE = Σ t|e| dt.
        sa::Metrics m(1.0, 0.5);
        m.add(sample(0.0, 1.0, 0.0, 0.5), 0.5);
        m.add(sample(0.5, -2.0, 0.0, -0.5), 0.5);
        m.add(sample(1.0, 2.0, 0.0, 0.5), 0.5);
        m.add(sample(1.5, 0.25, 0.0, -0.5), 0.5);
        const auto j = m.joints();
        SA_COMPARE_NEAR(j[0].iae, (1.0 + 2.0 + 2.0 + 0.25) * 0.5, 1e-15);
        SA_COMPARE_NEAR(j[0].itae, (0.0 * 1.0 + 0.5 * 2.0 + 1.0 * 2.0 + 1.5 * 0.25) * 0.5, 1e-15);
        SA_COMPARE_NEAR(j[1].iae, 4 * 0.5 * 0.5, 1e-15);
        SA_COMPARE_NEAR(j[1].itae, (0.0 + 0.5 + 1.0 + 1.5) * 0.5 * 0.5, 1e-15);
    }

    void iaeAndItaeOfADecay() {
        // e = exp(−t) over 10 s at 1 kHz: ∫|e| = 1 − e^−10, ∫t|e| = 1 − 11 e^−10; the
        // left rectangle rule overshoots a decreasing integrand by about dt/2 × e(0).
        sa::Metrics m;
        const double dt = 1e-3;
        for (int k = 0; k < 10000; ++k) m.add(sample(k * dt, -std::exp(-k * dt), 0.0), dt);
        const auto j = m.joints();
        SA_COMPARE_NEAR(j[0].iae, 1.0 - std::exp(-10.0) + dt / 2, 1e-6);
        SA_COMPARE_NEAR(j[0].itae, 1.0 - 11.0 * std::exp(-10.0), 1e-6);
    }

    void emptyAndReset() {
        sa::Metrics m(2.0, 0.1);
        QCOMPARE(m.joints()[0].rmsError, 0.0);
        m.add(sample(0.0, 3.0, 1.0), 0.1);
        QVERIFY(m.joints()[0].rmsError > 0.0);
        m.reset();
        QCOMPARE(m.samples(), 0L);
        QCOMPARE(m.joints()[0].rmsError, 0.0);
        QCOMPARE(m.joints()[0].maxTorque, 0.0);
        QCOMPARE(m.settleWindow(), 2.0);
        QCOMPARE(m.tolerance(), 0.1);
        // The first sample after a reset adds no variation against the old torque.
        m.add(sample(0.0, 0.0, 5.0), 0.1);
        QCOMPARE(m.joints()[0].chattering, 0.0);
    }

    // The metric table reads and writes the field it names, each its own: distinct
    // values in every field come back through get(), and set() changes that field only.
    void tableNamesItsOwnFields() {
        sa::JointMetrics m;
        m.rmsError = 1;
        m.maxErrorAfter = 2;
        m.settlingTime = 3;
        m.torqueEnergy = 4;
        m.chattering = 5;
        m.maxTorque = 6;
        m.steadyRms = 7;
        m.iae = 8;
        const char* names[] = {"rmsError",   "maxErrorAfter", "settlingTime", "torqueEnergy",
                               "chattering", "maxTorque",     "steadyRms",    "iae"};
        QCOMPARE(sa::metricTable().size(), std::size(names));
        for (std::size_t i = 0; i < std::size(names); ++i) {
            const sa::MetricInfo& info = sa::metricTable()[i];
            QCOMPARE(info.name, std::string_view(names[i]));
            QVERIFY(info.get(m) == std::optional<double>(static_cast<double>(i + 1)));
            QVERIFY(sa::findMetric(names[i]) == &info);
            sa::JointMetrics changed = m;
            info.set(changed, 10.0 * static_cast<double>(i + 1));
            for (std::size_t k = 0; k < std::size(names); ++k)
                QVERIFY(sa::metricTable()[k].get(changed) ==
                        std::optional<double>((k == i ? 10.0 : 1.0) * static_cast<double>(k + 1)));
        }
        // Only the figures that can be missing say so; only effort figures may be budgeted.
        QVERIFY(sa::findMetric("maxErrorAfter")->optional &&
                sa::findMetric("settlingTime")->optional);
        QVERIFY(!sa::findMetric("rmsError")->optional && !sa::findMetric("maxTorque")->optional);
        QVERIFY(sa::findMetric("chattering")->effort && !sa::findMetric("rmsError")->effort);
        QVERIFY(!sa::findMetric("maxErrorAfter")->get(sa::JointMetrics{}).has_value());
        QVERIFY(sa::findMetric("rms") == sa::findMetric("rmsError"));
        QVERIFY(sa::findMetric("rsm") == nullptr);
        QVERIFY(sa::findMetric("") == nullptr);
    }
};

QTEST_APPLESS_MAIN(TestMetrics)
#include "test_metrics.moc"
