// The core's generator against the laws it claims: standard normal draws (mean, variance,
// the normal CDF at a few points, the fourth moment, the far tail), reproducible from the
// seed, different streams unrelated, the state saved and restored exactly.
#include <QTest>

#include <cmath>
#include <vector>

#include "Tolerance.h"
#include "math/Random.h"

namespace {

constexpr int kN = 400000;

// Φ(x), the standard normal CDF.
double phi(double x) {
    return 0.5 * std::erfc(-x / std::sqrt(2.0));
}

}  // namespace

class TestRandom : public QObject {
    Q_OBJECT
  private slots:
    void normalDrawsFollowTheStandardNormal() {
        sa::Random r(7, 1);
        double sum = 0.0, sum2 = 0.0, sum4 = 0.0;
        const std::vector<double> cuts{-2.5, -1.0, 0.0, 0.5, 1.0, 2.0, 3.0};
        std::vector<int> below(cuts.size(), 0);
        int beyond = 0;  // |z| > 3.442619855899, the ziggurat's tail
        for (int i = 0; i < kN; ++i) {
            const double z = r.normal();
            sum += z;
            sum2 += z * z;
            sum4 += z * z * z * z;
            for (std::size_t c = 0; c < cuts.size(); ++c) below[c] += z < cuts[c];
            beyond += std::abs(z) > 3.442619855899;
        }
        const double n = kN;
        // Each figure within 4 of its standard errors: mean 1/√n, variance √(2/n), E z⁴ = 3
        // with standard error √(96/n), a fraction p with √(p(1 − p)/n).
        SA_COMPARE_NEAR(sum / n, 0.0, 4.0 / std::sqrt(n));
        SA_COMPARE_NEAR(sum2 / n, 1.0, 4.0 * std::sqrt(2.0 / n));
        SA_COMPARE_NEAR(sum4 / n, 3.0, 4.0 * std::sqrt(96.0 / n));
        for (std::size_t c = 0; c < cuts.size(); ++c) {
            const double p = phi(cuts[c]);
            SA_COMPARE_NEAR(below[c] / n, p, 4.0 * std::sqrt(p * (1.0 - p) / n));
        }
        const double tail = 2.0 * phi(-3.442619855899);  // 5.8e-4
        SA_COMPARE_NEAR(beyond / n, tail, 4.0 * std::sqrt(tail / n));
    }

    void uniformIsInTheOpenUnitInterval() {
        sa::Random r(3);
        double sum = 0.0;
        for (int i = 0; i < kN; ++i) {
            const double u = r.uniform();
            QVERIFY(u > 0.0 && u < 1.0);
            sum += u;
        }
        SA_COMPARE_NEAR(sum / kN, 0.5, 4.0 * std::sqrt(1.0 / 12.0 / kN));
    }

    void theSeedDecidesTheStream() {
        sa::Random a(42, 1), b(42, 1), c(43, 1), d(42, 2);
        int sameAsOtherSeed = 0, sameAsOtherStream = 0;
        for (int i = 0; i < 1000; ++i) {
            const double x = a.normal();
            QCOMPARE(b.normal(), x);
            sameAsOtherSeed += c.normal() == x;
            sameAsOtherStream += d.normal() == x;
        }
        QCOMPARE(sameAsOtherSeed, 0);
        QCOMPARE(sameAsOtherStream, 0);
    }

    void aSavedStateGoesOnExactly() {
        sa::Random a(5);
        for (int i = 0; i < 100; ++i) a.normal();
        const auto saved = a.save();
        sa::Random b(999);
        b.load(saved[0], saved[1]);
        for (int i = 0; i < 1000; ++i) QCOMPARE(b.normal(), a.normal());
    }
};

QTEST_APPLESS_MAIN(TestRandom)
#include "test_random.moc"
