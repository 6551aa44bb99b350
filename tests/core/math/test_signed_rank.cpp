// Wilcoxon's signed-rank test against its exact oracle, the enumeration of every sign
// pattern of the ranks, and against the normal approximation written out by hand; the
// Pareto front against the definition of dominance checked pair by pair. scipy's
// implementation is the third, independent check (check_signed_rank.py).
#include <QTest>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "math/ParetoFront.h"
#include "math/Random.h"
#include "math/SignedRank.h"

namespace {

// P(W⁺ ≤ w) for n untied ranks by visiting all 2ⁿ sign patterns.
double enumeratedCdf(int n, double w) {
    long below = 0;
    for (long mask = 0; mask < (1L << n); ++mask) {
        int sum = 0;
        for (int k = 0; k < n; ++k)
            if (mask & (1L << k)) sum += k + 1;
        if (sum <= w) ++below;
    }
    return double(below) / double(1L << n);
}

}  // namespace

class TestSignedRank : public QObject {
    Q_OBJECT
  private slots:
    void theNullDistributionIsTheEnumeratedOne() {
        for (int n : {1, 2, 5, 9, 14})
            for (double w = -1.0; w <= n * (n + 1) / 2 + 1; w += 1.0)
                QVERIFY2(
                    std::abs(sa::signedRankCdf(std::size_t(n), w) - enumeratedCdf(n, w)) < 1e-15,
                    qPrintable(QString("n = %1, w = %2").arg(n).arg(w)));
    }

    // Random untied samples of 4 to 16 pairs: the exact two-sided p is twice the enumerated
    // tail at min(W⁺, W⁻), and W⁺ + W⁻ = n(n+1)/2.
    void exactPValuesAreTheEnumeratedOnes() {
        sa::Random r(3, 9);
        for (int trial = 0; trial < 60; ++trial) {
            const int n = 4 + trial % 13;
            std::vector<double> a(static_cast<std::size_t>(n)), b(static_cast<std::size_t>(n));
            for (int i = 0; i < n; ++i) {
                a[std::size_t(i)] = r.normal() + 0.3 * (trial % 3);
                b[std::size_t(i)] = r.normal();
            }
            const sa::SignedRankResult t = sa::signedRankTest(a, b);
            QCOMPARE(t.method, sa::SignedRankMethod::Exact);
            QCOMPARE(t.n, std::size_t(n));
            QCOMPARE(t.wPlus + t.wMinus, n * (n + 1) / 2.0);
            const double want = std::min(1.0, 2.0 * enumeratedCdf(n, t.statistic));
            QVERIFY2(
                std::abs(t.pValue - want) < 1e-14,
                qPrintable(QString("trial %1: %2 against %3").arg(trial).arg(t.pValue).arg(want)));
        }
    }

    // A worked case: d = 1…10 all positive gives W⁻ = 0, p = 2/2¹⁰; one negative rank 1
    // gives W⁻ = 1, p = 2·2/2¹⁰.
    void aWorkedCase() {
        std::vector<double> a{1, 2, 3, 4, 5, 6, 7, 8, 9, 10}, zero(10, 0.0);
        sa::SignedRankResult t = sa::signedRankTest(a, zero);
        QCOMPARE(t.wMinus, 0.0);
        QCOMPARE(t.wPlus, 55.0);
        QCOMPARE(t.pValue, 2.0 / 1024.0);
        a[0] = -1;
        t = sa::signedRankTest(a, zero);
        QCOMPARE(t.statistic, 1.0);
        QCOMPARE(t.pValue, 4.0 / 1024.0);
    }

    // Ties and zeros: zeros are dropped, tied |d| share their mean rank, and the normal
    // approximation's variance loses Σ(t³ − t)/48.
    void tiesUseTheCorrectedNormalApproximation() {
        // d = 0, 1, −1, 2, 2, 2, −3, 4: zero dropped; |d| ranks 1.5 1.5 4 4 4 6 7.
        const std::vector<double> a{5, 6, 4, 7, 7, 7, 2, 9}, b{5, 5, 5, 5, 5, 5, 5, 5};
        const sa::SignedRankResult t = sa::signedRankTest(a, b);
        QCOMPARE(t.method, sa::SignedRankMethod::Normal);
        QCOMPARE(t.n, std::size_t(7));
        QCOMPARE(t.wMinus, 1.5 + 6.0);
        QCOMPARE(t.wPlus, 1.5 + 4.0 * 3 + 7.0);
        const double var = (7.0 * 8.0 * 15.0 - 0.5 * ((8.0 - 2.0) + (27.0 - 3.0))) / 24.0;
        const double z = (7.5 - 14.0) / std::sqrt(var);
        QVERIFY(std::abs(t.z - z) < 1e-15);
        QVERIFY(std::abs(t.pValue - std::erfc(std::abs(z) / std::sqrt(2.0))) < 1e-15);
    }

    // Beyond 50 pairs the approximation, which then agrees with the exact tail to 0.01.
    void largeSamplesAreApproximatedClosely() {
        sa::Random r(5, 2);
        std::vector<double> a(80), b(80);
        for (std::size_t i = 0; i < a.size(); ++i) {
            a[i] = r.normal() + 0.2;
            b[i] = r.normal();
        }
        const sa::SignedRankResult t = sa::signedRankTest(a, b);
        QCOMPARE(t.method, sa::SignedRankMethod::Normal);
        const double exact = std::min(1.0, 2.0 * sa::signedRankCdf(80, t.statistic));
        QVERIFY2(std::abs(t.pValue - exact) < 0.01, qPrintable(QString::number(t.pValue)));
    }

    void badSamplesAreRefused() {
        const std::vector<double> one{1.0}, two{1.0, 2.0}, nan{std::nan("")};
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, (void)sa::signedRankTest(one, two));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, (void)sa::signedRankTest(nan, one));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, (void)sa::signedRankTest(two, two));
    }

    // Random clouds with repeated coordinates: a point is on the front exactly when no
    // other dominates it (the first of equal points stands for them), in x order.
    void theFrontIsWhatNothingDominates() {
        sa::Random r(11, 4);
        for (int trial = 0; trial < 40; ++trial) {
            std::vector<sa::ParetoPoint> p(std::size_t(1 + trial));
            for (auto& q : p) q = {std::floor(8 * r.uniform()), std::floor(8 * r.uniform())};
            if (trial % 5 == 0) p.push_back({std::nan(""), -1.0});
            const std::vector<std::size_t> front = sa::paretoFront(p);
            std::vector<std::size_t> want;
            for (std::size_t i = 0; i < p.size(); ++i) {
                if (!std::isfinite(p[i].x)) continue;
                bool beaten = false;
                for (std::size_t j = 0; j < p.size() && !beaten; ++j) {
                    const bool noWorse = p[j].x <= p[i].x && p[j].y <= p[i].y;
                    const bool better = p[j].x < p[i].x || p[j].y < p[i].y;
                    const bool earlierTwin = j < i && p[j].x == p[i].x && p[j].y == p[i].y;
                    beaten = (noWorse && better) || earlierTwin;
                }
                if (!beaten) want.push_back(i);
            }
            std::sort(want.begin(), want.end(),
                      [&](std::size_t a, std::size_t b) { return p[a].x < p[b].x; });
            QCOMPARE(front, want);
        }
    }
};

QTEST_MAIN(TestSignedRank)
#include "test_signed_rank.moc"
