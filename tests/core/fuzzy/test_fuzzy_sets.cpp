// IT2 triangles, the uniform partition and the product t-norm of the grid rule base.
#include <QTest>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "Tolerance.h"
#include "fuzzy/It2Set.h"
#include "fuzzy/RuleBase.h"
#include "fuzzy/SetPair.h"

class TestFuzzySets : public QObject {
    Q_OBJECT
  private slots:
    void triangleValues() {
        const sa::Triangle t{1.0, 2.0, 4.0, 0.8};
        QCOMPARE(t(0.5), 0.0);
        QCOMPARE(t(1.0), 0.0);
        SA_COMPARE_NEAR(t(1.5), 0.4, 1e-15);
        QCOMPARE(t(2.0), 0.8);
        SA_COMPARE_NEAR(t(3.0), 0.4, 1e-15);
        QCOMPARE(t(4.0), 0.0);
        QCOMPARE(t(9.0), 0.0);
    }
    void shoulders() {
        sa::Triangle t{-1.0, 0.0, 1.0, 1.0};
        t.leftShoulder = true;
        QCOMPARE(t(-50.0), 1.0);
        SA_COMPARE_NEAR(t(0.25), 0.75, 1e-15);
        QCOMPARE(t(2.0), 0.0);
        // A foot on the apex is a shoulder even without the flag, never a division by zero.
        const sa::Triangle r{-1.0, 0.0, 0.0, 0.5};
        QCOMPARE(r(3.0), 0.5);
        SA_COMPARE_NEAR(r(-0.5), 0.25, 1e-15);
    }
    void footprintKeepsLowerBelowUpper() {
        for (double fou : {0.0, 0.2, 0.5, 0.9}) {
            const sa::It2Set s = sa::makeIt2Triangle(0.3, 0.7, fou);
            SA_COMPARE_NEAR(s.upper.right - s.upper.peak, 0.7 * (1 + fou), 1e-15);
            SA_COMPARE_NEAR(s.lower.right - s.lower.peak, 0.7 * (1 - fou), 1e-15);
            for (int i = -300; i <= 300; ++i) {
                const double x = 0.3 + i / 200.0;
                QVERIFY(s.mu_lower(x) >= 0.0);
                QVERIFY(s.mu_lower(x) <= s.mu_upper(x));
                if (fou == 0.0) QCOMPARE(s.mu_lower(x), s.mu_upper(x));
            }
        }
    }
    void uniformPartition() {
        const auto sets = sa::uniformPartition(-2.0, 2.0, 5, 0.0);
        QCOMPARE(sets.size(), std::size_t(5));
        for (int i = 0; i < 5; ++i)
            SA_COMPARE_NEAR(sets[static_cast<std::size_t>(i)].upper.peak, -2.0 + i, 1e-15);
        QVERIFY(sets.front().upper.leftShoulder && sets.front().lower.leftShoulder);
        QVERIFY(sets.back().upper.rightShoulder && sets.back().lower.rightShoulder);
        // fou = 0: a partition of unity everywhere, also beyond the ends (shoulders).
        for (int i = -400; i <= 400; ++i) {
            const double x = i / 100.0;
            double sum = 0.0;
            for (const auto& s : sets) sum += s.mu_upper(x);
            SA_COMPARE_NEAR(sum, 1.0, 1e-14);
        }
        // With a footprint the upper sets overlap more and the lower ones less.
        const auto wide = sa::uniformPartition(-2.0, 2.0, 5, 0.4);
        double su = 0.0, sl = 0.0;
        for (const auto& s : wide) su += s.mu_upper(0.5), sl += s.mu_lower(0.5);
        QVERIFY(su > 1.0);
        QVERIFY(sl < 1.0);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, sa::uniformPartition(0.0, 1.0, 1, 0.0));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, sa::uniformPartition(1.0, 1.0, 3, 0.0));
    }
    void productTNorm() {
        const auto a = sa::uniformPartition(-1.0, 1.0, 3, 0.3);
        const auto b = sa::uniformPartition(0.0, 4.0, 2, 0.3);
        const sa::GridRuleBase rules(a, b);
        QCOMPARE(rules.size(), 6);
        std::vector<sa::Firing> f;
        const double x1 = 0.35, x2 = 1.1;
        rules.fire(x1, x2, f);
        QCOMPARE(f.size(), std::size_t(6));
        std::vector<double> lo(6), up(6);
        rules.fire(x1, x2, lo, up);
        for (std::size_t i = 0; i < 3; ++i) {
            for (std::size_t j = 0; j < 2; ++j) {
                const std::size_t k = i * 2 + j;
                QCOMPARE(f[k].lower, a[i].mu_lower(x1) * b[j].mu_lower(x2));
                QCOMPARE(f[k].upper, a[i].mu_upper(x1) * b[j].mu_upper(x2));
                QCOMPARE(lo[k], f[k].lower);
                QCOMPARE(up[k], f[k].upper);
                QVERIFY(f[k].lower <= f[k].upper);
            }
        }
    }
    // The branch-free pair of memberships against the triangles' own code, to the bit, at
    // every kind of point: feet, apex, shoulders, flat sides of degenerate triangles,
    // outside the support, infinities and NaN.
    void setPairIsTheTrianglesToTheBit() {
        const auto same = [](double a, double b) {
            return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
        };
        std::vector<sa::It2Set> sets = sa::uniformPartition(-1.0, 1.0, 5, 0.3);
        for (const sa::It2Set& s : sa::uniformPartition(0.0, 4.0, 2, 0.0)) sets.push_back(s);
        sa::It2Set odd;  // feet on the apex without the shoulder flags, another height
        odd.upper = sa::Triangle{0.5, 0.5, 2.0, 0.8, false, false};
        odd.lower = sa::Triangle{-1.0, 0.5, 0.5, 0.6, false, false};
        sets.push_back(odd);
        std::vector<double> xs = {-std::numeric_limits<double>::infinity(),
                                  std::numeric_limits<double>::infinity(),
                                  std::numeric_limits<double>::quiet_NaN(), -0.0, 0.0};
        for (const sa::It2Set& s : sets)
            for (const sa::Triangle& t : {s.lower, s.upper})
                for (double x : {t.left, t.peak, t.right})
                    xs.insert(xs.end(), {x, std::nextafter(x, -10.0), std::nextafter(x, 10.0)});
        for (int i = 0; i <= 4000; ++i) xs.push_back(-3.0 + 7.0 * i / 4000.0);
        int checked = 0;
        for (const sa::It2Set& s : sets) {
            const sa::SetPair pair(s);
            for (double x : xs) {
                double lower = -1.0, upper = -1.0;
                pair.memberships(x, lower, upper);
                if (!same(lower, s.mu_lower(x)) || !same(upper, s.mu_upper(x)))
                    QFAIL(qPrintable(QString("x = %1: (%2, %3), the triangles say (%4, %5)")
                                         .arg(x, 0, 'g', 17)
                                         .arg(lower, 0, 'g', 17)
                                         .arg(upper, 0, 'g', 17)
                                         .arg(s.mu_lower(x), 0, 'g', 17)
                                         .arg(s.mu_upper(x), 0, 'g', 17)));
                ++checked;
            }
        }
        QVERIFY(checked > 30000);
        // And the rule base's firings through it, against the per-rule products.
        const sa::GridRuleBase rules(sets, sets);
        const std::size_t n = sets.size() * sets.size();
        std::vector<double> lo(n), up(n);
        for (double x1 : {-0.5, 0.0, 0.35, 2.5})
            for (double x2 : {-2.0, 0.5, 1.0, 3.9}) {
                rules.fire(x1, x2, lo, up);
                for (std::size_t i = 0; i < sets.size(); ++i)
                    for (std::size_t j = 0; j < sets.size(); ++j) {
                        const std::size_t k = i * sets.size() + j;
                        QVERIFY(same(lo[k], sets[i].mu_lower(x1) * sets[j].mu_lower(x2)));
                        QVERIFY(same(up[k], sets[i].mu_upper(x1) * sets[j].mu_upper(x2)));
                    }
            }
    }
};

QTEST_APPLESS_MAIN(TestFuzzySets)
#include "test_fuzzy_sets.moc"
