// Display decimation: min/max per column must keep every bucket's extremes.
#include <QTest>
#include <cmath>
#include <vector>

#include "Decimate.h"

using sa::Sample;

class TestDecimate : public QObject {
    Q_OBJECT
  private slots:
    void init() { QTest::failOnWarning(QRegularExpression(".*")); }

    void keepsEveryBucketsExtremes() {
        // A chattering signal: 10,000 samples, 100 columns.
        std::vector<Sample> s(10000);
        for (std::size_t i = 0; i < s.size(); ++i) {
            s[i].t = i * 1e-3;
            s[i].e[0] = std::sin(s[i].t * 3.0) + ((i % 7 == 0) ? 0.3 : 0.0);
        }
        const int columns = 100;
        const auto pts = sa::ui::decimateMinMax(
            s, [](const Sample& x) { return x.e[0]; }, 0.0, 10.0, columns);
        QVERIFY(pts.size() <= 2 * columns);
        // Brute-force oracle: each bucket's min and max appear among the points.
        for (int c = 0; c < columns; ++c) {
            double lo = 1e9, hi = -1e9;
            for (const Sample& x : s)
                if (std::floor(x.t / 0.1) == c)
                    lo = std::min(lo, x.e[0]), hi = std::max(hi, x.e[0]);
            bool haveLo = false, haveHi = false;
            for (const QPointF& p : pts) {
                if (std::floor(p.x() / 0.1) != c) continue;
                haveLo |= p.y() == lo;
                haveHi |= p.y() == hi;
            }
            QVERIFY2(haveLo && haveHi, qPrintable(QString("column %1").arg(c)));
        }
        for (qsizetype i = 1; i < pts.size(); ++i) QVERIFY(pts[i].x() > pts[i - 1].x());
    }

    void fewSamplesPassThrough() {
        std::vector<Sample> s(5);
        for (int i = 0; i < 5; ++i) s[i].t = i, s[i].q[1] = i * i;
        const auto pts = sa::ui::decimateMinMax(
            s, [](const Sample& x) { return x.q[1]; }, 0, 4, 10);
        QCOMPARE(pts.size(), 5);
        QCOMPARE(pts[3], QPointF(3, 9));
    }

    void strideKeepsLastAndBound() {
        std::vector<Sample> s(1001);
        for (int i = 0; i <= 1000; ++i) s[i].e[0] = i, s[i].de[0] = -i;
        const auto pts = sa::ui::decimateStride(
            s, [](const Sample& x) { return x.e[0]; }, [](const Sample& x) { return x.de[0]; }, 50);
        QVERIFY(pts.size() <= 50);
        QCOMPARE(pts.front(), QPointF(0, 0));
        QCOMPARE(pts.back(), QPointF(1000, -1000));
    }
};

QTEST_GUILESS_MAIN(TestDecimate)
#include "test_decimate.moc"
