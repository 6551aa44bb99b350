// The RMS error over the last seconds against a hand computation.
#include <QTest>
#include <vector>

#include "runs/RecentRms.h"

using sa::Sample;
using sa::ui::recentRms;

namespace {
// t = 0, 1, 2, 3, 4 with e₁ = 1 … 5 and e₂ = -2 throughout.
std::vector<Sample> ramp() {
    std::vector<Sample> s(5);
    for (int i = 0; i < 5; ++i) s[i].t = i, s[i].e[0] = i + 1, s[i].e[1] = -2;
    return s;
}
}  // namespace

class TestRecentRms : public QObject {
    Q_OBJECT
  private slots:
    void lastSecondsOnly() {
        // The last 2 s: t = 2, 3, 4, e₁ = 3, 4, 5: sqrt((9 + 16 + 25) / 3).
        const auto r = recentRms(ramp(), 2.0);
        QVERIFY(r);
        QCOMPARE((*r)[0], std::sqrt(50.0 / 3.0));
        QCOMPARE((*r)[1], 2.0);
    }
    void aWindowLongerThanTheRunIsTheWholeRun() {
        // sqrt((1 + 4 + 9 + 16 + 25) / 5) = sqrt(11)
        const auto r = recentRms(ramp(), 60.0);
        QVERIFY(r);
        QCOMPARE((*r)[0], std::sqrt(11.0));
    }
    void noSamplesNoFigure() { QVERIFY(!recentRms({}, 10.0)); }
    void aZeroWindowIsTheLastSample() {
        const auto r = recentRms(ramp(), 0.0);
        QVERIFY(r);
        QCOMPARE((*r)[0], 5.0);
    }
};

QTEST_APPLESS_MAIN(TestRecentRms)
#include "test_recent_rms.moc"
