// Specifications a run meets or not, and the exact binomial interval of the fraction
// that meets one: against closed forms, and against an independent root search on the
// binomial tail sums that define the interval.
#include <QTest>

#include <cmath>

#include "math/ClopperPearson.h"
#include "run/Spec.h"

using namespace sa;

namespace {

// P(X >= k) and P(X <= k) for X ~ Binomial(n, p), summed term by term in logs.
double tailAtLeast(std::size_t k, std::size_t n, double p) {
    double s = 0.0;
    for (std::size_t i = k; i <= n; ++i) {
        const double di = double(i), dn = double(n);
        s += std::exp(std::lgamma(dn + 1) - std::lgamma(di + 1) - std::lgamma(dn - di + 1) +
                      di * std::log(p) + (dn - di) * std::log1p(-p));
    }
    return s;
}
double tailAtMost(std::size_t k, std::size_t n, double p) {
    return k == n ? 1.0 : 1.0 - tailAtLeast(k + 1, n, p);
}

// The p in (0, 1) where a monotone f crosses target, by bisection to machine precision.
template <class F>
double crossing(F f, double target, bool increasing) {
    double lo = 0.0, hi = 1.0;
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        ((f(mid) < target) == increasing ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

std::array<JointMetrics, 2> joints(double rms1, double rms2, double chat = 10.0) {
    std::array<JointMetrics, 2> j{};
    j[0].rmsError = rms1;
    j[1].rmsError = rms2;
    j[0].chattering = j[1].chattering = chat;
    j[0].maxErrorAfter = j[1].maxErrorAfter = 0.01;
    return j;
}

}  // namespace

class TestSpec : public QObject {
    Q_OBJECT
  private slots:
    void closedFormsAtTheEnds() {
        // k = 0: upper = 1 - (α/2)^(1/n); k = n: lower = (α/2)^(1/n).
        const ProportionInterval none = clopperPearson(0, 10);
        QCOMPARE(none.lower, 0.0);
        QVERIFY(std::abs(none.upper - (1.0 - std::pow(0.025, 0.1))) < 1e-12);
        const ProportionInterval all = clopperPearson(10, 10);
        QCOMPARE(all.upper, 1.0);
        QVERIFY(std::abs(all.lower - std::pow(0.025, 0.1)) < 1e-12);
        QCOMPARE(all.estimate, 1.0);
    }
    void halfOfTenIsTheTextbookInterval() {
        // 5 of 10 at 95 %: [0.187086, 0.812914] (symmetric about 1/2).
        const ProportionInterval r = clopperPearson(5, 10);
        QVERIFY(std::abs(r.lower - 0.1870860) < 5e-7);
        QVERIFY(std::abs(r.upper - 0.8129140) < 5e-7);
        QVERIFY(std::abs(r.lower + r.upper - 1.0) < 1e-12);
    }
    void matchesTheBinomialTails() {
        for (const std::size_t n : {1u, 7u, 50u, 200u})
            for (std::size_t k = 0; k <= n; k += (n > 50 ? 13 : 1))
                for (const double level : {0.9, 0.95, 0.99}) {
                    const double a = (1.0 - level) / 2;
                    const ProportionInterval r = clopperPearson(k, n, level);
                    const double lower =
                        k == 0 ? 0.0
                               : crossing([&](double p) { return tailAtLeast(k, n, p); }, a, true);
                    const double upper =
                        k == n ? 1.0
                               : crossing([&](double p) { return tailAtMost(k, n, p); }, a, false);
                    const QByteArray where = QByteArray::number(qulonglong(k)) + " of " +
                                             QByteArray::number(qulonglong(n)) + " at " +
                                             QByteArray::number(level);
                    QVERIFY2(std::abs(r.lower - lower) < 1e-9, where + " lower");
                    QVERIFY2(std::abs(r.upper - upper) < 1e-9, where + " upper");
                }
    }
    void refusesImpossibleCounts() {
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, (void)clopperPearson(0, 0));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, (void)clopperPearson(3, 2));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, (void)clopperPearson(1, 2, 1.0));
    }

    void parsesBounds() {
        Spec s;
        QVERIFY(!parseSpec("rms<=0.02, chattering <= 50,maxErrorAfter>=0", s));
        QCOMPARE(s.bounds.size(), std::size_t(3));
        QCOMPARE(s.bounds[1].metric, std::string("chattering"));
        QVERIFY(s.bounds[1].atMost);
        QCOMPARE(s.bounds[1].limit, 50.0);
        QVERIFY(!s.bounds[2].atMost);
        QCOMPARE(s.text(), std::string("rms<=0.02,chattering<=50,maxErrorAfter>=0"));
    }
    void refusesBadBoundsByName() {
        const struct {
            const char* text;
            const char* says;
        } cases[] = {
            {"rsm<=0.02", "unknown metric 'rsm'"},
            {"rms<0.02", "'rms<0.02' has no <= or >="},
            {"rms=0.02", "has no <= or >="},
            {"rms<=", "not a finite number"},
            {"rms<=abc", "'rms<=abc': the limit is not a finite number"},
            {"rms<=inf", "not a finite number"},
            {"rms<=0.1,", "an empty bound"},
            {"", "an empty bound"},
        };
        for (const auto& c : cases) {
            Spec s;
            s.bounds.push_back({"rms", true, 1.0});
            const auto why = parseSpec(c.text, s);
            QVERIFY2(why && why->find(c.says) != std::string::npos,
                     (std::string(c.text) + " -> " + why.value_or("(accepted)")).c_str());
            QCOMPARE(s.bounds.size(), std::size_t(1));  // refused: out untouched
        }
    }
    void boundsHoldOnBothJoints() {
        Spec s;
        QVERIFY(!parseSpec("rms<=0.02,chattering<=50", s));
        QVERIFY(s.metBy(RunStatus::Finished, joints(0.01, 0.02)));
        QVERIFY(!s.metBy(RunStatus::Finished, joints(0.01, 0.03)));
        QVERIFY(!s.metBy(RunStatus::Finished, joints(0.03, 0.01)));
        QVERIFY(!s.metBy(RunStatus::Finished, joints(0.01, 0.01, 50.5)));
        QVERIFY(!s.metBy(RunStatus::Diverged, joints(0.0, 0.0)));
        QVERIFY(!s.metBy(RunStatus::Running, joints(0.0, 0.0)));
    }
    void aMissingFigureFailsItsBound() {
        Spec s;
        QVERIFY(!parseSpec("maxErrorAfter<=1", s));
        std::array<JointMetrics, 2> j = joints(0.0, 0.0);
        QVERIFY(s.metBy(RunStatus::Finished, j));
        j[1].maxErrorAfter.reset();
        QVERIFY(!s.metBy(RunStatus::Finished, j));
    }
};

QTEST_APPLESS_MAIN(TestSpec)
#include "test_spec.moc"
