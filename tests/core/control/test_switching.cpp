// The switching functions of the reaching law and fsmc's fuzzy switching function.
#include <QTest>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "Tolerance.h"
#include "control/Fsmc.h"
#include "control/SwitchingFunction.h"
#include "math/Clamp.h"

namespace {

/// An independent Mamdani evaluation: the rule base written out in full (all three
/// rules, shouldered input sets), max–min inference, centroid by the trapezoid rule on
/// a fine grid. No symmetry is assumed.
double fuzzyOracle(double x) {
    const double muN = std::clamp(-x, 0.0, 1.0);
    const double muZ = std::max(0.0, 1.0 - std::abs(x));
    const double muP = std::clamp(x, 0.0, 1.0);
    auto tri = [](double y, double c) { return std::max(0.0, 1.0 - std::abs(y - c)); };
    const int n = 400000;
    const double a = -2.0, b = 2.0, h = (b - a) / n;
    double area = 0.0, moment = 0.0;
    for (int i = 0; i <= n; ++i) {
        const double y = a + i * h;
        const double mu = std::max(
            {std::min(muN, tri(y, -1.0)), std::min(muZ, tri(y, 0.0)), std::min(muP, tri(y, 1.0))});
        const double w = (i == 0 || i == n) ? 0.5 : 1.0;
        area += w * mu * h;
        moment += w * y * mu * h;
    }
    return moment / area;
}

}  // namespace

class TestSwitching : public QObject {
    Q_OBJECT
  private slots:
    void signFunction() {
        QCOMPARE(sa::switching(sa::SwitchingKind::Sign, 1e-9, 0.05), 1.0);
        QCOMPARE(sa::switching(sa::SwitchingKind::Sign, -3.0, 0.05), -1.0);
        QCOMPARE(sa::switching(sa::SwitchingKind::Sign, 0.0, 0.05), 0.0);
    }
    void saturationLinearInsideLayer() {
        const double phi = 0.05;
        for (double s : {-0.049, -0.02, 0.0, 0.001, 0.03, 0.05})
            SA_COMPARE_NEAR(sa::switching(sa::SwitchingKind::Saturation, s, phi), s / phi, 1e-15);
        QCOMPARE(sa::switching(sa::SwitchingKind::Saturation, 0.06, phi), 1.0);
        QCOMPARE(sa::switching(sa::SwitchingKind::Saturation, -7.0, phi), -1.0);
    }
    // sign and sat are written without branches; they must still be the textbook ternaries
    // to the bit, signed zeros, the bounds themselves, infinities and NaN included.
    void signAndSaturationAreTheTernariesToTheBit() {
        const auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v); };
        const double inf = std::numeric_limits<double>::infinity();
        const double nan = std::numeric_limits<double>::quiet_NaN();
        const double phi = 0.05;
        std::vector<double> xs = {0.0,   -0.0,  phi,
                                  -phi,  inf,   -inf,
                                  nan,   -nan,  std::numeric_limits<double>::denorm_min(),
                                  1e300, -1e300};
        for (int i = -300; i <= 300; ++i) xs.push_back(i * 3.7e-4);
        for (double b : {phi, -phi})
            xs.insert(xs.end(), {std::nextafter(b, 0.0), std::nextafter(b, 2.0 * b)});
        for (double x : xs) {
            const double sign = x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0);
            const double r = x / phi;
            const double sat = r > 1.0 ? 1.0 : (r < -1.0 ? -1.0 : r);
            QCOMPARE(bits(sa::switching(sa::SwitchingKind::Sign, x, phi)), bits(sign));
            QCOMPARE(bits(sa::switching(sa::SwitchingKind::Saturation, x, phi)), bits(sat));
            QCOMPARE(bits(sa::clampNoBranch(x, -0.02, 0.03)),
                     bits(x > 0.03 ? 0.03 : (x < -0.02 ? -0.02 : x)));
        }
    }
    void allOddBoundedMonotone() {
        for (auto k :
             {sa::SwitchingKind::Sign, sa::SwitchingKind::Saturation, sa::SwitchingKind::Tanh}) {
            double prev = -2.0;
            for (int i = -400; i <= 400; ++i) {
                const double s = i * 0.001;
                const double v = sa::switching(k, s, 0.05);
                QCOMPARE(sa::switching(k, -s, 0.05), -v);
                QVERIFY(std::abs(v) <= 1.0);
                QVERIFY(v >= prev);
                prev = v;
            }
        }
        SA_COMPARE_NEAR(sa::switching(sa::SwitchingKind::Tanh, 0.05, 0.05), std::tanh(1.0), 1e-15);
    }
    void fuzzyMatchesIndependentMamdani() {
        for (double x : {-3.0, -1.0, -0.9, -0.63, -0.5, -0.2, -0.05, 0.0, 0.1, 0.2, 0.37, 0.5, 0.75,
                         0.99, 1.0, 1.5})
            SA_COMPARE_NEAR(sa::fuzzySwitching(x), fuzzyOracle(x), 1e-8);
    }
    void fuzzyOddMonotoneSaturating() {
        double prev = -2.0;
        for (int i = -3000; i <= 3000; ++i) {
            const double x = i * 0.001;
            const double v = sa::fuzzySwitching(x);
            QCOMPARE(sa::fuzzySwitching(-x), -v);
            QVERIFY(std::abs(v) <= 1.0);
            QVERIFY2(v >= prev, std::to_string(x).c_str());
            prev = v;
        }
        QCOMPARE(sa::fuzzySwitching(0.0), 0.0);
        SA_COMPARE_NEAR(sa::fuzzySwitching(1.0), 1.0, 1e-15);
        SA_COMPARE_NEAR(sa::fuzzySwitching(42.0), 1.0, 1e-15);
        SA_COMPARE_NEAR(sa::fuzzySwitching(-1.0), -1.0, 1e-15);
        // Z and P fire equally at 1/2: the clipped sets are symmetric about 1/2.
        SA_COMPARE_NEAR(sa::fuzzySwitching(0.5), 0.5, 1e-15);
        // Not the saturation function in disguise: centroid defuzzification bends it.
        QVERIFY(std::abs(sa::fuzzySwitching(0.2) - 0.2) > 0.03);
    }
};

QTEST_APPLESS_MAIN(TestSwitching)
#include "test_switching.moc"
