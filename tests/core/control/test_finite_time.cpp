// The reaching-time bound after eq. (23), against hand computation.
#include <QTest>

#include <cmath>

#include "Tolerance.h"
#include "control/FiniteTimeBound.h"

class TestFiniteTime : public QObject {
    Q_OBJECT
  private slots:
    void handComputed() {
        // k1 = 2, k2 = 0.5, α = 2, β = 1.5, k01 = 5, k02 = 0.5; e0 = 0.2, ė0 = 1:
        // S0 = 0.2 + 2·0.04 + 0.5·1 = 0.78, |ė|^(β−1) = 1, β1 = 2·1.5·5·0.5 = 7.5,
        // β2 = √2·1.5·0.5·0.5, V0 = 0.78²/2. β1 V0^½ / β2 = k01 |S0| / k02 = 7.8, so
        // t_c = (2/7.5) ln(8.8).
        sa::NftsmcParams s;
        s.k1 = 2.0, s.k2 = 0.5, s.alpha = 2.0, s.beta = 1.5;
        sa::ReachingParams r;
        r.k01 = 5.0, r.k02 = 0.5;
        const sa::FiniteTimeBound b = sa::finiteTimeBound(s, r, 0.2, 1.0);
        QVERIFY(b.finite);
        SA_COMPARE_NEAR(b.v0, 0.5 * 0.78 * 0.78, 1e-15);
        SA_COMPARE_NEAR(b.beta1, 7.5, 1e-15);
        SA_COMPARE_NEAR(b.beta2, std::sqrt(2.0) * 0.375, 1e-15);
        SA_COMPARE_NEAR(b.tc, 2.0 / 7.5 * std::log(8.8), 1e-14);
        QVERIFY(!b.note.empty());
    }
    void handComputedNegativeSide() {
        // ė0 = −0.25: |ė|^(1/2) = 0.5, S0 = −(0.2 + 0.08 + 0.5·0.125) = −0.3425,
        // β1 = 3.75, t_c = (2/3.75) ln(1 + 5·0.3425/0.5).
        sa::NftsmcParams s;
        s.k1 = 2.0, s.k2 = 0.5, s.alpha = 2.0, s.beta = 1.5;
        sa::ReachingParams r;
        r.k01 = 5.0, r.k02 = 0.5;
        const sa::FiniteTimeBound b = sa::finiteTimeBound(s, r, -0.2, -0.25);
        QVERIFY(b.finite);
        SA_COMPARE_NEAR(b.beta1, 3.75, 1e-15);
        SA_COMPARE_NEAR(b.tc, 2.0 / 3.75 * std::log(1.0 + 5.0 * 0.3425 / 0.5), 1e-14);
    }
    void noBoundAtZeroErrorRate() {
        // β1 and β2 carry |ė|^(β−1) = 0 at ė = 0: the paper's bound does not exist.
        const sa::FiniteTimeBound b = sa::finiteTimeBound({}, {}, 0.2, 0.0);
        QVERIFY(!b.finite);
        QVERIFY(std::isinf(b.tc));
        QCOMPARE(b.beta1, 0.0);
        QCOMPARE(b.beta2, 0.0);
        QVERIFY2(b.note.find("de = 0") != std::string::npos, b.note.c_str());
    }
    void onTheSurfaceAlready() {
        const sa::FiniteTimeBound b = sa::finiteTimeBound({}, {}, 0.0, 0.0);
        QVERIFY(b.finite);
        QCOMPARE(b.tc, 0.0);
        QCOMPARE(b.v0, 0.0);
    }
};

QTEST_APPLESS_MAIN(TestFiniteTime)
#include "test_finite_time.moc"
