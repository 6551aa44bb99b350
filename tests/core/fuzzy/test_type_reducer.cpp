// Type reducers against the docs/model.md §3 vectors and an exact vertex-enumeration oracle.
#include <QTest>

#include <algorithm>
#include <array>
#include <limits>
#include <random>
#include <vector>

#include "Tolerance.h"
#include "fuzzy/It2Set.h"
#include "fuzzy/TypeReducer.h"

namespace {

using sa::TypeReducerKind;
using Vec = std::vector<double>;

constexpr std::array<TypeReducerKind, 3> kExact{
    TypeReducerKind::KarnikMendel, TypeReducerKind::EnhancedKM, TypeReducerKind::Eiasc};
constexpr std::array<TypeReducerKind, 6> kAll{
    TypeReducerKind::Paper, TypeReducerKind::KarnikMendel, TypeReducerKind::EnhancedKM,
    TypeReducerKind::Eiasc, TypeReducerKind::NieTan,       TypeReducerKind::Type1};

sa::Interval reduce(TypeReducerKind k, const Vec& yl, const Vec& yr, const Vec& lo, const Vec& up) {
    return sa::typeReduce(k, yl, yr, lo, up);
}

/// The exact interval by its definition: the extremes lie at vertices of the
/// firing box, so enumerate all 2^N of them (vertices with Σ f = 0 are not outputs).
sa::Interval vertexOracle(const Vec& yl, const Vec& yr, const Vec& lo, const Vec& up) {
    const std::size_t n = yl.size();
    double l = std::numeric_limits<double>::infinity();
    double r = -std::numeric_limits<double>::infinity();
    for (unsigned mask = 0; mask < (1u << n); ++mask) {
        double den = 0.0, numL = 0.0, numR = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            const double f = (mask >> i) & 1u ? up[i] : lo[i];
            den += f;
            numL += yl[i] * f;
            numR += yr[i] * f;
        }
        if (!(den > 0.0)) continue;
        l = std::min(l, numL / den);
        r = std::max(r, numR / den);
    }
    if (!std::isfinite(l)) return sa::Interval{0.0, 0.0, false};
    return sa::Interval{l, r, true};
}

struct Case {
    Vec yl, yr, lo, up;
};

Case vectorA() {
    return {
        {-1, -.5, 0, .5, 1}, {-.8, -.3, .2, .7, 1.2}, {.1, .4, .6, .2, .05}, {.3, .7, .9, .5, .2}};
}

Case vectorE() {
    Case c;
    c.lo = {.05, .1, .2, .35, .5, .45, .3, .2, .1, .05};
    for (int i = 0; i < 10; ++i) {
        c.yl.push_back(i - 4.5);
        c.yr.push_back(i - 4.5 + 0.5);
        c.up.push_back(c.lo[static_cast<std::size_t>(i)] + 0.25);
    }
    return c;
}

/// Random cases of N rules, with the awkward ones mixed in by `shape`.
Case randomCase(std::mt19937& rng, int n, int shape) {
    std::uniform_real_distribution<double> y(-5.0, 5.0), w(0.0, 2.0), u01(0.0, 1.0);
    Case c;
    for (int i = 0; i < n; ++i) {
        double a = y(rng);
        if (shape == 4 && i > 0) a = c.yl.back();  // ties in the consequents
        c.yl.push_back(a);
        c.yr.push_back(a + w(rng));
        const double up = u01(rng);
        c.up.push_back(up);
        c.lo.push_back(up * u01(rng));
    }
    std::uniform_int_distribution<int> pick(0, n - 1);
    switch (shape) {
        case 1:  // one rule fires
            for (int i = 0, only = pick(rng); i < n; ++i)
                if (i != only)
                    c.lo[static_cast<std::size_t>(i)] = c.up[static_cast<std::size_t>(i)] = 0.0;
            break;
        case 2:  // every lower firing zero
            std::fill(c.lo.begin(), c.lo.end(), 0.0);
            break;
        case 3:  // no rule fires
            std::fill(c.lo.begin(), c.lo.end(), 0.0);
            std::fill(c.up.begin(), c.up.end(), 0.0);
            break;
        case 5:  // some rules silent, some with lower == upper
            for (int i = 0; i < n; i += 2)
                c.lo[static_cast<std::size_t>(i)] = c.up[static_cast<std::size_t>(i)] =
                    (i % 4 == 0) ? 0.0 : c.up[static_cast<std::size_t>(i)];
            break;
        default:
            break;
    }
    return c;
}

}  // namespace

class TestTypeReducer : public QObject {
    Q_OBJECT
  private slots:
    void namesRoundTrip() {
        for (TypeReducerKind k : kAll) {
            TypeReducerKind parsed = TypeReducerKind::Paper;
            QVERIFY(sa::parseTypeReducer(sa::toString(k), parsed));
            QVERIFY(parsed == k);
        }
        QCOMPARE(QString::fromUtf8(sa::toString(TypeReducerKind::NieTan).data(), 7),
                 QString("nie-tan"));
        TypeReducerKind out = TypeReducerKind::Eiasc;
        QVERIFY(!sa::parseTypeReducer("KM", out));
        QVERIFY(!sa::parseTypeReducer("", out));
        QVERIFY(out == TypeReducerKind::Eiasc);
    }

    void notesVectorA() {
        const Case c = vectorA();
        for (TypeReducerKind k : kExact) {
            const sa::Interval i = reduce(k, c.yl, c.yr, c.lo, c.up);
            QVERIFY(i.fired);
            SA_COMPARE_NEAR(i.l, -0.270270270270270, 1e-12);
            SA_COMPARE_NEAR(i.r, 0.283333333333333, 1e-12);
        }
        SA_COMPARE_NEAR(sa::defuzzify(TypeReducerKind::NieTan, c.yl, c.yr, c.lo, c.up),
                        0.011392405063291, 1e-12);
        const sa::Interval oracle = vertexOracle(c.yl, c.yr, c.lo, c.up);
        SA_COMPARE_NEAR(oracle.l, -0.270270270270270, 1e-12);
        SA_COMPARE_NEAR(oracle.r, 0.283333333333333, 1e-12);
    }

    void notesVectorE() {
        const Case c = vectorE();
        for (TypeReducerKind k : kExact) {
            const sa::Interval i = reduce(k, c.yl, c.yr, c.lo, c.up);
            SA_COMPARE_NEAR(i.l, -0.939393939393939, 1e-12);
            SA_COMPARE_NEAR(i.r, 1.378787878787879, 1e-12);
        }
        SA_COMPARE_NEAR(sa::defuzzify(TypeReducerKind::NieTan, c.yl, c.yr, c.lo, c.up),
                        0.221830985915493, 1e-12);
    }

    void paperEquationOneByHand() {
        // eq. (1) on vector A: y_l = Σ f̲ w_l / Σ f̲, y_r = Σ f̄ w_r / Σ f̄, then eq. (2).
        const Case c = vectorA();
        const double yl = (-0.1 - 0.2 + 0 + 0.1 + 0.05) / 1.35;
        const double yr = (-0.24 - 0.21 + 0.18 + 0.35 + 0.24) / 2.6;
        const sa::Interval i = reduce(TypeReducerKind::Paper, c.yl, c.yr, c.lo, c.up);
        SA_COMPARE_NEAR(i.l, yl, 1e-15);
        SA_COMPARE_NEAR(i.r, yr, 1e-15);
        SA_COMPARE_NEAR(sa::defuzzify(TypeReducerKind::Paper, c.yl, c.yr, c.lo, c.up),
                        0.5 * (yl + yr), 1e-15);
        // Type1: the upper firings with the consequent centres.
        const double t1 = (-0.27 - 0.28 + 0.09 + 0.3 + 0.22) / 2.6;
        SA_COMPARE_NEAR(sa::defuzzify(TypeReducerKind::Type1, c.yl, c.yr, c.lo, c.up), t1, 1e-15);
    }

    void centroidOfDiscretizedSet() {
        // docs/model.md §3: x = 0:0.1:10, UMF = tri(0, 5, 10), LMF = tri(1, 5, 9, height 0.6).
        const sa::Triangle umf{0.0, 5.0, 10.0, 1.0};
        const sa::Triangle lmf{1.0, 5.0, 9.0, 0.6};
        Vec x, lo, up;
        for (int i = 0; i <= 100; ++i) {
            x.push_back(i / 10.0);
            lo.push_back(lmf(x.back()));
            up.push_back(umf(x.back()));
        }
        for (TypeReducerKind k : kExact) {
            const sa::Interval c = reduce(k, x, x, lo, up);
            SA_COMPARE_NEAR(c.l, 4.279144698301, 1e-11);
            SA_COMPARE_NEAR(c.r, 5.720855301699, 1e-11);
        }
    }

    void exactReducersMatchVertexOracle() {
        std::mt19937 rng(20240611);
        int cases = 0;
        for (int n = 1; n <= 12; ++n) {
            for (int rep = 0; rep < 90; ++rep, ++cases) {
                const Case c = randomCase(rng, n, rep % 6);
                const sa::Interval want = vertexOracle(c.yl, c.yr, c.lo, c.up);
                for (TypeReducerKind k : kExact) {
                    const sa::Interval got = reduce(k, c.yl, c.yr, c.lo, c.up);
                    QCOMPARE(got.fired, want.fired);
                    SA_COMPARE_NEAR(got.l, want.l, 1e-12);
                    SA_COMPARE_NEAR(got.r, want.r, 1e-12);
                }
                if (!want.fired) continue;
                // The paper's y_l, y_r and Nie–Tan are weighted averages over the
                // firing box, so they cannot leave the exact interval.
                const sa::Interval p = reduce(TypeReducerKind::Paper, c.yl, c.yr, c.lo, c.up);
                QVERIFY(p.l >= want.l - 1e-12 && p.l <= want.r + 1e-12);
                QVERIFY(p.r >= want.l - 1e-12 && p.r <= want.r + 1e-12);
                for (TypeReducerKind k : {TypeReducerKind::NieTan, TypeReducerKind::Type1}) {
                    const double v = sa::defuzzify(k, c.yl, c.yr, c.lo, c.up);
                    QVERIFY2(v >= want.l - 1e-12 && v <= want.r + 1e-12,
                             qPrintable(QString("%1 = %2 outside [%3, %4]")
                                            .arg(QString::fromUtf8(sa::toString(k).data()))
                                            .arg(v)
                                            .arg(want.l)
                                            .arg(want.r)));
                }
            }
        }
        QVERIFY(cases >= 1000);
    }

    void oneRuleFiring() {
        const Vec yl{-2.0, 0.5, 3.0}, yr{-1.0, 1.5, 4.0}, lo{0.0, 0.2, 0.0}, up{0.0, 0.7, 0.0};
        for (TypeReducerKind k : kAll) {
            const sa::Interval i = reduce(k, yl, yr, lo, up);
            QVERIFY(i.fired);
            SA_COMPARE_NEAR(i.mid(), 1.0, 1e-15);
        }
        for (TypeReducerKind k : kExact) {
            const sa::Interval i = reduce(k, yl, yr, lo, up);
            SA_COMPARE_NEAR(i.l, 0.5, 1e-15);
            SA_COMPARE_NEAR(i.r, 1.5, 1e-15);
        }
    }

    void allLowerZeroPaperFallsBackToUpper() {
        const Vec yl{-1.0, 0.0, 2.0}, yr{-0.5, 1.0, 2.5}, lo{0, 0, 0}, up{0.5, 1.0, 0.25};
        const sa::Interval p = reduce(TypeReducerKind::Paper, yl, yr, lo, up);
        QVERIFY(p.fired);
        SA_COMPARE_NEAR(p.l, (-0.5 + 0.0 + 0.5) / 1.75, 1e-15);
        SA_COMPARE_NEAR(p.r, (-0.25 + 1.0 + 0.625) / 1.75, 1e-15);
        // The exact interval then reaches the extreme consequents of the firing rules.
        for (TypeReducerKind k : kExact) {
            const sa::Interval i = reduce(k, yl, yr, lo, up);
            SA_COMPARE_NEAR(i.l, -1.0, 1e-15);
            SA_COMPARE_NEAR(i.r, 2.5, 1e-15);
        }
    }

    void noRuleFiring() {
        const Vec y{1.0, 2.0}, zero{0.0, 0.0};
        for (TypeReducerKind k : kAll) {
            const sa::Interval i = reduce(k, y, y, zero, zero);
            QVERIFY(!i.fired);
            QCOMPARE(i.l, 0.0);
            QCOMPARE(i.r, 0.0);
            QCOMPARE(sa::defuzzify(k, y, y, zero, zero), 0.0);
        }
        const Vec empty;
        for (TypeReducerKind k : kAll) QVERIFY(!reduce(k, empty, empty, empty, empty).fired);
    }

    void zeroFootprintMakesEveryReducerAgree() {
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> y(-3.0, 3.0), f(0.0, 1.0);
        for (int rep = 0; rep < 200; ++rep) {
            const int n = 1 + rep % 20;
            Vec yl, yr, firing;
            for (int i = 0; i < n; ++i) {
                yl.push_back(y(rng));
                yr.push_back(yl.back() + 0.5 * f(rng));
                firing.push_back(f(rng));
            }
            const double want = sa::defuzzify(TypeReducerKind::Type1, yl, yr, firing, firing);
            for (TypeReducerKind k : kAll)
                SA_COMPARE_NEAR(sa::defuzzify(k, yl, yr, firing, firing), want, 1e-12);
            const sa::Interval p = reduce(TypeReducerKind::Paper, yl, yr, firing, firing);
            for (TypeReducerKind k : kExact) {
                const sa::Interval i = reduce(k, yl, yr, firing, firing);
                SA_COMPARE_NEAR(i.l, p.l, 1e-12);
                SA_COMPARE_NEAR(i.r, p.r, 1e-12);
            }
        }
    }

    void largeRuleBaseTakesTheSlowPath() {
        // Above the stack capacity (64): compare with a scan over every switch
        // point k = 0..N of the sorted rules, exact by the switch-point theorem.
        std::mt19937 rng(99);
        std::uniform_real_distribution<double> y(-10.0, 10.0), u01(0.0, 1.0);
        const int n = 300;
        Vec yl, lo, up;
        for (int i = 0; i < n; ++i) {
            yl.push_back(y(rng));
            up.push_back(u01(rng));
            lo.push_back(up.back() * u01(rng));
        }
        std::vector<int> idx(n);
        for (int i = 0; i < n; ++i) idx[static_cast<std::size_t>(i)] = i;
        std::sort(idx.begin(), idx.end(), [&](int a, int b) {
            return yl[static_cast<std::size_t>(a)] < yl[static_cast<std::size_t>(b)];
        });
        double wantL = std::numeric_limits<double>::infinity(), wantR = -wantL;
        for (int k = 0; k <= n; ++k) {
            double nl = 0, dl = 0, nr = 0, dr = 0;
            for (int j = 0; j < n; ++j) {
                const auto i = static_cast<std::size_t>(idx[static_cast<std::size_t>(j)]);
                const double fl = j < k ? up[i] : lo[i], fr = j < k ? lo[i] : up[i];
                nl += yl[i] * fl, dl += fl, nr += yl[i] * fr, dr += fr;
            }
            wantL = std::min(wantL, nl / dl);
            wantR = std::max(wantR, nr / dr);
        }
        for (TypeReducerKind k : kExact) {
            const sa::Interval i = reduce(k, yl, yl, lo, up);
            SA_COMPARE_NEAR(i.l, wantL, 1e-11);
            SA_COMPARE_NEAR(i.r, wantR, 1e-11);
        }
    }

    void tiedConsequentsConverge() {
        // Many equal consequents: rounding must not make KM/EKM cycle between switch points.
        for (int n : {2, 9, 49, 80}) {
            Vec y(static_cast<std::size_t>(n), 1.7), lo, up;
            for (int i = 0; i < n; ++i) {
                up.push_back(0.1 + 0.9 * ((i * 37) % 11) / 10.0);
                lo.push_back(up.back() * ((i * 13) % 7) / 7.0);
            }
            for (TypeReducerKind k : kAll) {
                const sa::Interval i = reduce(k, y, y, lo, up);
                SA_COMPARE_NEAR(i.l, 1.7, 1e-14);
                SA_COMPARE_NEAR(i.r, 1.7, 1e-14);
            }
        }
    }

    void mismatchedLengthsRefused() {
        const Vec a{1.0, 2.0}, b{1.0};
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 sa::typeReduce(TypeReducerKind::Eiasc, a, a, a, b));
    }
};

QTEST_APPLESS_MAIN(TestTypeReducer)
#include "test_type_reducer.moc"
