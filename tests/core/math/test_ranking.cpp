// Ranking laws with ties: a law clearly lower than another places above it, two laws that
// differ only by noise share a place, the p-values are the signed-rank test's with Holm's
// correction, and bad input is refused.
#include <QTest>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "math/Random.h"
#include "math/Ranking.h"
#include "math/SignedRank.h"

namespace {

// Observations of four laws on 40 shared scenarios: each scenario has its own difficulty
// (shared by all laws, as a real validation set does), law 1 is 0.5 worse throughout,
// law 2 differs from law 0 by symmetric noise only, law 3 is 0.2 better than law 0.
std::vector<std::vector<double>> fourLaws() {
    sa::Random r(21, 3);
    std::vector<std::vector<double>> v(4, std::vector<double>(40));
    for (std::size_t i = 0; i < 40; ++i) {
        const double difficulty = 2.0 + r.normal();
        v[0][i] = difficulty + 0.05 * r.normal();
        v[1][i] = difficulty + 0.5 + 0.05 * r.normal();
        v[2][i] = difficulty + 0.05 * r.normal();
        v[3][i] = difficulty - 0.2 + 0.05 * r.normal();
    }
    return v;
}

}  // namespace

class TestRanking : public QObject {
    Q_OBJECT
  private slots:
    void clearDifferencesRankAndNoiseTies() {
        const auto v = fourLaws();
        const sa::Ranking r = sa::rankLaws(v);
        QCOMPARE(r.place, (std::vector<std::size_t>{2, 4, 2, 1}));
        QCOMPARE(r.pairs.size(), std::size_t(6));
        const auto& tie = r.pairs[1];  // (0, 2)
        QCOMPARE(tie.a, std::size_t(0));
        QCOMPARE(tie.b, std::size_t(2));
        QVERIFY(!tie.significant && tie.adjustedP >= 0.05);
        QVERIFY(r.pairs[0].significant && r.pairs[0].aLower);   // 0 against 1: 0 is lower
        QVERIFY(r.pairs[2].significant && !r.pairs[2].aLower);  // 0 against 3: 3 is lower
        QVERIFY(std::abs(r.pairs[0].medianDifference + 0.5) < 0.05);
    }

    // Each adjusted p: the raw p of the signed-rank test times the number of hypotheses
    // not yet rejected (m − k for the k-th smallest, from 0), kept non-decreasing, capped.
    void pValuesAreHolmAdjustedSignedRankOnes() {
        const auto v = fourLaws();
        const sa::Ranking r = sa::rankLaws(v, 0.01);
        std::vector<double> raw;
        for (const sa::PairComparison& c : r.pairs) {
            QCOMPARE(c.pValue, sa::signedRankTest(v[c.a], v[c.b]).pValue);
            raw.push_back(c.pValue);
        }
        std::vector<std::size_t> order(raw.size());
        std::iota(order.begin(), order.end(), 0);
        std::stable_sort(order.begin(), order.end(),
                         [&](std::size_t i, std::size_t j) { return raw[i] < raw[j]; });
        double floor = 0.0;
        for (std::size_t k = 0; k < order.size(); ++k) {
            floor = std::max(floor, std::min(1.0, double(raw.size() - k) * raw[order[k]]));
            QCOMPARE(r.pairs[order[k]].adjustedP, floor);
            QCOMPARE(r.pairs[order[k]].significant, floor < 0.01);
        }
    }

    void identicalLawsShareFirstPlace() {
        const std::vector<std::vector<double>> v{{1, 2, 3}, {1, 2, 3}};
        const sa::Ranking r = sa::rankLaws(v);
        QCOMPARE(r.place, (std::vector<std::size_t>{1, 1}));
        QCOMPARE(r.pairs[0].pValue, 1.0);
    }

    void badInputIsRefused() {
        const std::vector<std::vector<double>> one{{1, 2}}, uneven{{1, 2}, {1}},
            nan{{1, std::nan("")}, {1, 2}};
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, (void)sa::rankLaws(one));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, (void)sa::rankLaws(uneven));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, (void)sa::rankLaws(nan));
        const std::vector<std::vector<double>> two{{1, 2}, {2, 3}};
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, (void)sa::rankLaws(two, 1.0));
    }
};

QTEST_MAIN(TestRanking)
#include "test_ranking.moc"
