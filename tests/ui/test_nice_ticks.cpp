// Nice ticks against hand-computed cases: steps 1, 2 or 5 × 10ⁿ, values k · step,
// labels with the step's decimals and zero as "0".
#include <QTest>
#include <vector>

#include "plot/NiceTicks.h"

using sa::ui::niceStep;
using sa::ui::niceTicks;
using sa::ui::tickLabel;

namespace {
QStringList labels(const sa::ui::Ticks& t) {
    QStringList out;
    for (double v : t.values) out << tickLabel(v, t.step);
    return out;
}
}  // namespace

class TestNiceTicks : public QObject {
    Q_OBJECT
  private slots:
    void stepsAreOneTwoOrFive() {
        QCOMPARE(niceStep(0.7), 1.0);
        QCOMPARE(niceStep(1.0), 1.0);
        QCOMPARE(niceStep(1.01), 2.0);
        QCOMPARE(niceStep(2.3), 5.0);  // never 2.5
        QCOMPARE(niceStep(5.0), 5.0);
        QCOMPARE(niceStep(6.0), 10.0);
        QCOMPARE(niceStep(0.03), 0.05);
        QCOMPARE(niceStep(1.2e-5), 2e-5);
        QCOMPARE(niceStep(0.1 + 0.2), 0.5);
    }

    // The S chart of :paper-sine: [-0.3, 0.3]; summing 0.1 from -0.3 gives
    // 5.55e-17 at zero, k · 0.1 gives 0 exactly.
    void zeroIsExactAndPrintedZero() {
        const auto t = niceTicks(-0.3, 0.3, 7);
        QCOMPARE(t.step, 0.1);
        QCOMPARE(t.values.size(), std::size_t(7));
        QCOMPARE(t.values[3], 0.0);
        QCOMPARE(labels(t), QStringList({"-0.3", "-0.2", "-0.1", "0", "0.1", "0.2", "0.3"}));
        QCOMPARE(tickLabel(-2.77556e-17, 0.1), QString("0"));
        QCOMPARE(tickLabel(-0.0, 0.05), QString("0"));
    }

    // Hand-computed: span / (maxTicks - 1) rounded up to 1, 2 or 5 × 10ⁿ, then coarser
    // until at most maxTicks multiples lie in the range.
    void handComputedCases() {
        // 10 / 4 = 2.5 -> 5: 0, 5, 10
        QCOMPARE(labels(niceTicks(0, 10, 5)), QStringList({"0", "5", "10"}));
        // 10 / 5 = 2: 0 … 10 is six ticks
        QCOMPARE(labels(niceTicks(0, 10, 6)), QStringList({"0", "2", "4", "6", "8", "10"}));
        // a scrolling window [3.7, 13.7], 5 ticks: step 5 -> 5, 10
        QCOMPARE(labels(niceTicks(3.7, 13.7, 5)), QStringList({"5", "10"}));
        // 0.09 / 3 = 0.03 -> 0.05 leaves zero alone; 0.02 would give five
        QCOMPARE(labels(niceTicks(-0.045, 0.045, 4)), QStringList({"0"}));
        // 0.12 / 3 = 0.04 -> 0.05 (the phase plane's narrow x axis)
        QCOMPARE(labels(niceTicks(-0.06, 0.06, 4)), QStringList({"-0.05", "0", "0.05"}));
        // 0.0123·2 / 4 = 0.00615 -> 0.01: -0.01, 0, 0.01
        QCOMPARE(labels(niceTicks(-0.0123, 0.0123, 5)), QStringList({"-0.01", "0", "0.01"}));
        // decimals follow the step: two for 0.05, one for 0.1
        QCOMPARE(labels(niceTicks(0.2, 0.35, 4)), QStringList({"0.20", "0.25", "0.30", "0.35"}));
        QCOMPARE(labels(niceTicks(0.2, 0.36, 4)), QStringList({"0.2", "0.3"}));
        // large and tiny: exponent form
        QCOMPARE(labels(niceTicks(0, 3e6, 4)), QStringList({"0", "1e+06", "2e+06", "3e+06"}));
        QCOMPARE(labels(niceTicks(-2e-5, 2e-5, 5)),
                 QStringList({"-2e-05", "-1e-05", "0", "1e-05", "2e-05"}));
        QCOMPARE(labels(niceTicks(0, 1500, 4)), QStringList({"0", "500", "1000", "1500"}));
    }

    void endsWithinSlackCountAsInside() {
        // 0.1 + 0.2 = 0.30000000000000004: still has its tick 0.3
        QCOMPARE(labels(niceTicks(0.0, 0.1 + 0.2, 4)), QStringList({"0", "0.1", "0.2", "0.3"}));
    }

    void neverMoreThanAskedForNorFewerThanTwoAsked() {
        for (int n = 2; n <= 12; ++n)
            for (double span : {0.37, 1.0, 7.3, 123.0, 4e-4})
                QVERIFY(niceTicks(-span / 3, span, n).values.size() <= std::size_t(n));
        QCOMPARE(niceTicks(0, 1, 1).values.size(), std::size_t(2));  // 0 and 1 with maxTicks < 2
        QCOMPARE(niceTicks(2, 2, 5).values.front(), 2.0);            // an empty range grows by one
    }

    // A y axis of data in [-0.315, 0.315] (±0.3 padded by 5 %) over a short chart:
    // step 0.1 (7 ticks on [-0.35, 0.35]) and 0.2 (5 on [-0.4, 0.4]) are refused,
    // 0.5 rounds the ends out to [-0.5, 0.5] with 3 ticks.
    void fitTakesTheFinestStepThatFits() {
        auto atMost = [](std::size_t n) {
            return [n](const sa::ui::Ticks& t) { return t.values.size() <= n; };
        };
        const auto a = sa::ui::fitTicks(-0.315, 0.315, true, atMost(4));
        QCOMPARE(a.lo, -0.5);
        QCOMPARE(a.hi, 0.5);
        QCOMPARE(labels(a.ticks), QStringList({"-0.5", "0", "0.5"}));
        const auto b = sa::ui::fitTicks(-0.315, 0.315, true, atMost(5));
        QCOMPARE(b.lo, -0.4);
        QCOMPARE(b.hi, 0.4);
        QCOMPARE(labels(b.ticks), QStringList({"-0.4", "-0.2", "0", "0.2", "0.4"}));
        const auto c = sa::ui::fitTicks(-0.315, 0.315, true, atMost(11));
        QCOMPARE(labels(c.ticks), QStringList({"-0.3", "-0.2", "-0.1", "0", "0.1", "0.2", "0.3"}));
        QCOMPARE(c.lo, -0.35);
        // Fixed ends (a scrolling time window) stay as given.
        const auto d = sa::ui::fitTicks(2.345, 12.345, false, atMost(4));
        QCOMPARE(d.lo, 2.345);
        QCOMPARE(d.hi, 12.345);
        QCOMPARE(labels(d.ticks), QStringList({"5", "10"}));
        // Nothing fits: whole steps, so two ticks remain at least.
        const auto e = sa::ui::fitTicks(0.1, 0.9, true, [](const sa::ui::Ticks&) { return false; });
        QCOMPARE(labels(e.ticks), QStringList({"0", "1"}));
    }
};

QTEST_APPLESS_MAIN(TestNiceTicks)
#include "test_nice_ticks.moc"
