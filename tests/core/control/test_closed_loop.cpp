// Every controller's closed loop on the paper's case, with a test-local RK4 plant
// (ClosedLoop.h): |e| < 0.05 rad per joint for t ≥ 5 s, nominal and uncertain+disturbed;
// and the surface gains matched so the comparison is fair.
#include <QTest>

#include <cmath>
#include <cstdio>
#include <functional>

#include "ClosedLoop.h"
#include "Tolerance.h"
#include "control/Nftsmc.h"
#include "control/Ntsmc.h"
#include "control/Tsmc.h"

namespace {

constexpr double kE0 = 0.2;    // rad, the paper's initial error on both joints
constexpr double kE1 = 0.002;  // rad, 1 % of it

/// On a first-order surface S(e, ė) = 0, the time for e to fall from kE0 to kE1:
/// ė(e) solved from the surface by bisection, t = ∫ de / |ė(e)| by the midpoint rule
/// in ln e.
double surfaceTime(const std::function<double(double, double)>& surface) {
    auto rate = [&](double e) {
        double lo = -1e3, hi = 0.0;  // S is increasing in ė; S(e, 0) > 0 for e > 0
        for (int i = 0; i < 200; ++i) {
            const double mid = 0.5 * (lo + hi);
            (surface(e, mid) > 0.0 ? hi : lo) = mid;
        }
        return 0.5 * (lo + hi);
    };
    const int n = 4000;
    const double a = std::log(kE1), b = std::log(kE0), h = (b - a) / n;
    double t = 0.0;
    for (int i = 0; i < n; ++i) {
        const double e = std::exp(a + (i + 0.5) * h);
        t += e * h / std::abs(rate(e));
    }
    return t;
}

/// The same time for ctc: ë = −kd ė − kp e from (kE0, 0), last time |e| > kE1.
double ctcTime(const sa::CtcParams& c) {
    double e = kE0, de = 0.0, t = 0.0, last = 0.0;
    const double h = 1e-5;
    auto f = [&](double x, double v) { return -c.kd * v - c.kp * x; };
    while (t < 10.0) {
        const double k1x = de, k1v = f(e, de);
        const double k2x = de + 0.5 * h * k1v, k2v = f(e + 0.5 * h * k1x, de + 0.5 * h * k1v);
        const double k3x = de + 0.5 * h * k2v, k3v = f(e + 0.5 * h * k2x, de + 0.5 * h * k2v);
        const double k4x = de + h * k3v, k4v = f(e + h * k3x, de + h * k3v);
        e += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
        de += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
        t += h;
        if (std::abs(e) > kE1) last = t;
    }
    return last;
}

}  // namespace

class TestClosedLoop : public QObject {
    Q_OBJECT
  private slots:
    void surfaceGainsMatched() {
        const sa::ControlParams p;
        const double linear = std::log(kE0 / kE1) / p.linear.lambda;
        const double nftsmc = surfaceTime(
            [&](double e, double de) { return sa::Nftsmc::slidingSurface(p.nftsmc, e, de); });
        const double tsmc = surfaceTime(
            [&](double e, double de) { return sa::Tsmc::slidingSurface(p.tsmc, e, de); });
        const double ntsmc = surfaceTime(
            [&](double e, double de) { return sa::Ntsmc::slidingSurface(p.ntsmc, e, de); });
        const double ctc = ctcTime(p.ctc);
        std::printf(
            "on-surface time 0.2 -> 0.002 rad: linear %.3f s, nftsmc %.3f s, tsmc %.3f s, "
            "ntsmc %.3f s, ctc %.3f s\n",
            linear, nftsmc, tsmc, ntsmc, ctc);
        for (double t : {nftsmc, tsmc, ntsmc, ctc}) SA_COMPARE_NEAR(t, linear, 0.05 * linear);
    }

    void tracking_data() {
        QTest::addColumn<int>("kind");
        QTest::addColumn<bool>("uncertain");
        for (sa::ControllerKind k : sa::allControllers()) {
            // nftsmc-t2 differs from nftsmc only in its model (the fuzzy one, tested in
            // tests/core/fuzzy and through the Simulation); on the exact model it is nftsmc.
            if (k == sa::ControllerKind::NftsmcT2) continue;
            const std::string name(sa::toString(k));
            QTest::newRow((name + " nominal").c_str()) << static_cast<int>(k) << false;
            QTest::newRow((name + " uncertain").c_str()) << static_cast<int>(k) << true;
        }
    }
    void tracking() {
        QFETCH(int, kind);
        QFETCH(bool, uncertain);
        sa::ControlParams p;
        p.controller.kind = static_cast<sa::ControllerKind>(kind);
        const sa::ArmParams nominal;
        const auto c = sa::makeController(p, std::make_shared<sa::ExactNominalModel>(nominal));
        sa::test::ClosedLoopCase k;
        k.rate = 1000.0;
        if (uncertain) {
            k.plant.m1 *= 1.1;  // 10 % of the nominal values (section V)
            k.plant.m2 *= 1.1;
            k.disturbed = true;
        }
        const sa::test::ClosedLoopResult r = sa::test::runClosedLoop(*c, k, nominal, p.reaching);
        std::printf(
            "%-6s %-9s rms (%.4f, %.4f) rad  max|e| t>=5s (%.5f, %.5f) rad  "
            "max|tau| (%.2f, %.2f) N m  max|D|/bound %.2f\n",
            std::string(sa::toString(p.controller.kind)).c_str(),
            uncertain ? "uncertain" : "nominal", r.rms(0), r.rms(1), r.maxErrorAfter(0),
            r.maxErrorAfter(1), r.maxTorque(0), r.maxTorque(1), r.maxBoundRatio);
        QVERIFY(r.finite);
        QVERIFY2(r.maxErrorAfter.maxCoeff() < 0.05, "tracking error after 5 s");
        // Sane torques: gravity alone needs up to (m1 + m2) l1 g = 19.6 N m on joint 1.
        QVERIFY(r.maxTorque.maxCoeff() < 60.0);
        // The defaults' claim: the bound of eq. (8) covers the paper's uncertainty.
        if (uncertain) QVERIFY(r.maxBoundRatio < 1.0);
    }
};

QTEST_APPLESS_MAIN(TestClosedLoop)
#include "test_closed_loop.moc"
