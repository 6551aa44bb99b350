// SinCos::shifted and JointTrig against the library's sin and cos of the shifted angle:
// over a dense grid of θ and δ the series and angle-addition formulas agree to a few
// units in the last place, the fallback beyond the series' range is the library itself,
// and the RK4 plant that uses them follows an RK4 that calls the library at every stage.
#include <QTest>

#include <cmath>
#include <cstdio>
#include <string>

#include "dynamics/AnalyticPlant.h"
#include "dynamics/JointTrig.h"

namespace {

using sa::ArmState;
using sa::SinCos;
using sa::Vec2;

constexpr double kUlpOfOne = 2.220446049250313e-16;  // spacing of doubles in [1, 2)

std::string show(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", v);
    return buf;
}

// Largest |shifted − library| over θ ∈ [−θmax, θmax] and δ ∈ [−δmax, δmax], in ulps of 1.
double worstShiftError(double thetaMax, double deltaMax, int n) {
    double worst = 0.0;
    for (int i = 0; i <= n; ++i) {
        const double theta = -thetaMax + 2.0 * thetaMax * i / n;
        const SinCos at = SinCos::of(theta);
        for (int j = 0; j <= n; ++j) {
            const double delta = -deltaMax + 2.0 * deltaMax * j / n;
            const SinCos got = at.shifted(theta, delta);
            // The library on θ + δ rounded: that rounding (≤ ½ ulp of θ) is itself part of
            // the difference, so the grid stays where |θ| < 4 and it is below 2.3e-16.
            const double x = theta + delta;
            worst = std::max({worst, std::abs(got.s - std::sin(x)) / kUlpOfOne,
                              std::abs(got.c - std::cos(x)) / kUlpOfOne});
        }
    }
    return worst;
}

}  // namespace

class TestJointTrig : public QObject {
    Q_OBJECT
  private slots:
    void ofIsTheLibrary() {
        for (double x : {-7.0, -1.0, 0.0, 0.3, 2.5, 100.0}) {
            const SinCos sc = SinCos::of(x);
            QCOMPARE(sc.s, std::sin(x));
            QCOMPARE(sc.c, std::cos(x));
        }
    }

    void shiftedAgreesWithTheLibrary() {
        // 401 × 401 pairs over |θ| ≤ 3.5, |δ| ≤ 1/16. Measured: 1.5 ulps of 1 (3.3e-16).
        const double worst = worstShiftError(3.5, SinCos::kSeriesLimit, 400);
        QVERIFY2(worst <= 3.0, show(worst).c_str());
    }

    void shiftedIsExactForSmallSteps() {
        // The RK4 stages' typical offsets, |δ| ≤ 1e-3: measured 1.5 ulps.
        const double worst = worstShiftError(3.5, 1e-3, 400);
        QVERIFY2(worst <= 2.0, show(worst).c_str());
    }

    void zeroShiftChangesNothing() {
        for (double x : {-2.0, 0.0, 0.7, 3.0}) {
            const SinCos at = SinCos::of(x), same = at.shifted(x, 0.0);
            QCOMPARE(same.s, at.s);
            QCOMPARE(same.c, at.c);
        }
    }

    void largeStepsFallBackToTheLibrary() {
        // Beyond the series' range (and for a non-finite δ) shifted() is the library's.
        const double theta = 0.4;
        const SinCos at = SinCos::of(theta);
        for (double delta : {0.0626, -0.5, 3.0}) {
            const SinCos got = at.shifted(theta, delta);
            QCOMPARE(got.s, std::sin(theta + delta));
            QCOMPARE(got.c, std::cos(theta + delta));
        }
        const SinCos nan = at.shifted(theta, std::nan(""));
        QVERIFY(std::isnan(nan.s) && std::isnan(nan.c));
    }

    void differenceAngle() {
        // sin(q1 − q2), cos(q1 − q2) from the joints' sines, against the library.
        for (double q1 : {-1.5, -0.2, 0.0, 0.9, 2.8}) {
            for (double q2 : {-3.0, -0.7, 0.0, 0.4, 1.6}) {
                const auto trig = sa::JointTrig::of(Vec2(q1, q2));
                QVERIFY(std::abs(trig.sinDiff() - std::sin(q1 - q2)) < 4 * kUlpOfOne);
                QVERIFY(std::abs(trig.cosDiff() - std::cos(q1 - q2)) < 4 * kUlpOfOne);
            }
        }
    }

    void plantStepsLikeAnRk4OnTheLibrarySines() {
        // An independent RK4 step written here on ArmModel::acceleration(x, Γ), which takes
        // the library's sines at every stage, against one plant step, which shifts them, from
        // each state of 10 s at 1 kHz under a torque that swings the arm fast. One step at a
        // time: over a whole run the arm's chaotic motion would grow rounding exponentially.
        // Measured: max |Δq| 0, |Δq̇| 1.8e-15 rad/s (one ulp at 15 rad/s): rounding only.
        sa::AnalyticPlant plant(sa::ArmParams{}, sa::CoriolisForm::Correct);
        const sa::ArmModel& m = plant.model();
        ArmState x{Vec2(0.2, 0.8), Vec2(0.0, 3.0)};
        const double h = 1e-3;
        double worstQ = 0.0, worstDq = 0.0, fastest = 0.0;
        for (int k = 0; k < 10000; ++k) {
            const double t = k * h;
            const Vec2 tau(8.0 * std::sin(3.0 * t), 4.0 * std::cos(5.0 * t));
            const auto f = [&](const ArmState& s) {
                return ArmState{s.dq, m.acceleration(s, tau)};
            };
            const auto along = [](const ArmState& s, const ArmState& d, double c) {
                return ArmState{s.q + c * d.q, s.dq + c * d.dq};
            };
            plant.reset(x);
            plant.advance(tau, h);
            const ArmState k1 = f(x), k2 = f(along(x, k1, h / 2)), k3 = f(along(x, k2, h / 2)),
                           k4 = f(along(x, k3, h));
            x.q += (h / 6) * (k1.q + 2 * k2.q + 2 * k3.q + k4.q);
            x.dq += (h / 6) * (k1.dq + 2 * k2.dq + 2 * k3.dq + k4.dq);
            worstQ = std::max(worstQ, (plant.state().q - x.q).cwiseAbs().maxCoeff());
            worstDq = std::max(worstDq, (plant.state().dq - x.dq).cwiseAbs().maxCoeff());
            fastest = std::max(fastest, x.dq.cwiseAbs().maxCoeff());
        }
        QVERIFY2(fastest > 10.0, show(fastest).c_str());  // the run is a fast one
        QVERIFY2(worstQ < 1e-14, show(worstQ).c_str());
        QVERIFY2(worstDq < 2e-14, show(worstDq).c_str());
    }
};

QTEST_APPLESS_MAIN(TestJointTrig)
#include "test_joint_trig.moc"
