// SinCos and JointTrig against the C library's sin and cos: of() within 2 units in the last
// place over dense grids and random angles up to its reduction limit, and the library
// itself beyond; shifted() within a few units in the last place of the library's value at
// θ + δ; and the RK4 plant that uses them steps like an RK4 that calls the library.
#include <QTest>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "dynamics/AnalyticPlant.h"
#include "math/JointTrig.h"

namespace {

using sa::ArmState;
using sa::SinCos;
using sa::Vec2;

constexpr double kUlpOfOne = 2.220446049250313e-16;  // spacing of doubles in [1, 2)
// SinCos::of's 2 ulps plus the library's own error (glibc documents < 1 ulp, not exact
// rounding, and picks its implementation by CPU).
constexpr double kOfBound = 3.0;

// |got − want| in units of the last place of want (the spacing of doubles at |want|).
double ulps(double got, double want) {
    const double a = std::abs(want);
    const double spacing = std::nextafter(a, INFINITY) - a;
    return std::abs(got - want) / spacing;
}

// Largest error of SinCos::of in ulps of the library's value, over n angles from gen.
template <class Gen>
double worstOfError(int n, Gen gen) {
    double worst = 0.0;
    for (int i = 0; i < n; ++i) {
        const double x = gen(i);
        const SinCos sc = SinCos::of(x);
        worst = std::max({worst, ulps(sc.s, std::sin(x)), ulps(sc.c, std::cos(x))});
    }
    return worst;
}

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
        const SinCos at = SinCos::library(theta);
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

class TestSinCos : public QObject {
    Q_OBJECT
  private slots:
    void ofAgreesWithTheLibraryOnAGrid() {
        // 2·10⁶ angles over |θ| ≤ 20 (the joints, the disturbance's ωt early in a run),
        // relative to each value, so the zeros of sin and cos are checked too. Measured: 2
        // against glibc 2.36's sin and cos; the bound allows the oracle its own last place.
        const double worst = worstOfError(2000000, [](int i) { return -20.0 + 2e-5 * i; });
        QVERIFY2(worst <= kOfBound, show(worst).c_str());
    }

    void ofAgreesWithTheLibraryUpToItsLimit() {
        // Random angles of every size up to the reduction limit (an hour at 100 rad/s is
        // 3.6·10⁵ rad), log-uniform in |θ| and of both signs. Measured: 2 (as above).
        std::mt19937_64 rng(7);
        std::uniform_real_distribution<double> lg(-30.0, std::log2(SinCos::kReduceLimit));
        const double worst = worstOfError(1000000, [&](int i) {
            const double x = std::exp2(lg(rng));
            return i % 2 ? x : -x;
        });
        QVERIFY2(worst <= kOfBound, show(worst).c_str());
    }

    void ofSpecialValues() {
        // Exact where the arithmetic is: θ = 0 and tiny θ, where r = θ and the series end in
        // terms far below θ's last place; and the multiples of π/2 to within their rounding.
        QCOMPARE(SinCos::of(0.0).s, 0.0);
        QCOMPARE(SinCos::of(0.0).c, 1.0);
        QCOMPARE(SinCos::of(1e-200).s, 1e-200);
        QCOMPARE(SinCos::of(-1e-9).s, std::sin(-1e-9));
        QCOMPARE(SinCos::of(-1e-9).c, 1.0);
        for (int k = -8; k <= 8; ++k) {
            const double x = k * 1.5707963267948966;
            QVERIFY(ulps(SinCos::of(x).s, std::sin(x)) <= kOfBound);
            QVERIFY(ulps(SinCos::of(x).c, std::cos(x)) <= kOfBound);
        }
    }

    void ofBeyondItsLimitIsTheLibrary() {
        for (double x : {std::nextafter(SinCos::kReduceLimit, INFINITY), -3e6, 1e300, -1e17}) {
            QCOMPARE(SinCos::of(x).s, std::sin(x));
            QCOMPARE(SinCos::of(x).c, std::cos(x));
        }
        for (double x : {std::nan(""), double(INFINITY), -double(INFINITY)}) {
            const SinCos sc = SinCos::of(x);
            QVERIFY(std::isnan(sc.s) && std::isnan(sc.c));
        }
    }

    void shiftedAgreesWithTheLibrary() {
        // 401 × 401 pairs over |θ| ≤ 3.5, |δ| ≤ 1/16. Measured: 1.5 ulps of 1 (3.3e-16).
        const double worst = worstShiftError(3.5, SinCos::kSeriesLimit, 400);
        QVERIFY2(worst <= 3.0, show(worst).c_str());
    }

    void shiftedIsExactForSmallSteps() {
        // The RK4 stages' typical offsets, |δ| ≤ 1e-3: measured 1.5 ulps, as for all |δ|
        // (the bound of 3 leaves the library its own last place, as kOfBound does).
        const double worst = worstShiftError(3.5, 1e-3, 400);
        QVERIFY2(worst <= 3.0, show(worst).c_str());
    }

    void zeroShiftChangesNothing() {
        for (double x : {-2.0, 0.0, 0.7, 3.0}) {
            const SinCos at = SinCos::library(x), same = at.shifted(x, 0.0);
            QCOMPARE(same.s, at.s);
            QCOMPARE(same.c, at.c);
        }
    }

    void largeStepsFallBackToOf() {
        // Beyond the series' range (and for a non-finite δ) shifted() is of(θ + δ).
        const double theta = 0.4;
        const SinCos at = SinCos::of(theta);
        for (double delta : {0.0626, -0.5, 3.0}) {
            const SinCos got = at.shifted(theta, delta), want = SinCos::of(theta + delta);
            QCOMPARE(got.s, want.s);
            QCOMPARE(got.c, want.c);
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
        // An independent RK4 step written here that takes the C library's sines at every
        // stage, against one plant step, which shifts its own (SinCos::of) ones, from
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

QTEST_APPLESS_MAIN(TestSinCos)
#include "test_sin_cos.moc"
