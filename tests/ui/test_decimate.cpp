// Display decimation: min/max per column must keep every column's extremes, cap
// the point count, and keep its columns when the window scrolls.
#include <QTest>
#include <cmath>
#include <map>
#include <vector>

#include "plot/Decimate.h"
#include "plot/DecimationCache.h"

using sa::Sample;
using sa::ui::SampleValue;

namespace {

// A chattering run at 1 kHz from t = 0: a sine with a spike every 7th sample and
// a single large spike at `spikeAt` seconds.
std::vector<Sample> chattering(std::size_t n, double spikeAt = -1.0) {
    std::vector<Sample> s(n);
    for (std::size_t i = 0; i < n; ++i) {
        s[i].t = i * 1e-3;
        s[i].e[0] = std::sin(s[i].t * 3.0) + ((i % 7 == 0) ? 0.3 : 0.0);
        s[i].tau[1] = std::cos(s[i].t * 11.0) * 20.0 - ((i % 5 == 0) ? 4.0 : 0.0);
        if (spikeAt >= 0 && std::abs(s[i].t - spikeAt) < 5e-4) s[i].tau[1] = 1e3;
    }
    return s;
}

double e0(const Sample& x) {
    return x.e[0];
}
double tau1(const Sample& x) {
    return x.tau[1];
}

// The brute-force oracle, written from the header's contract alone: group the
// samples by column k = floor(t * (columns / (t1 - t0))); each column gives its
// first minimum and first maximum, in time order, once if they are the same sample.
QList<QPointF> oracle(const std::vector<Sample>& s, SampleValue v, double t0, double t1,
                      int columns) {
    QList<QPointF> out;
    if (s.size() <= std::size_t(2 * columns) || !(t1 > t0)) {
        for (const Sample& x : s) out.append({x.t, v(x)});
        return out;
    }
    const double perSecond = columns / (t1 - t0);
    std::map<double, std::vector<std::size_t>> byColumn;
    for (std::size_t i = 0; i < s.size(); ++i)
        byColumn[std::floor(s[i].t * perSecond)].push_back(i);
    for (const auto& [k, idx] : byColumn) {
        std::size_t lo = idx[0], hi = idx[0];
        for (std::size_t i : idx) {
            if (v(s[i]) < v(s[lo])) lo = i;
            if (v(s[i]) > v(s[hi])) hi = i;
        }
        out.append({s[std::min(lo, hi)].t, v(s[std::min(lo, hi)])});
        if (lo != hi) out.append({s[std::max(lo, hi)].t, v(s[std::max(lo, hi)])});
    }
    return out;
}

}  // namespace

class TestDecimate : public QObject {
    Q_OBJECT
  private slots:
    void init() { QTest::failOnWarning(QRegularExpression(".*")); }

    void matchesTheBruteForceOracle() {
        // A scrolling 10 s window whose ends are not on the column grid.
        const std::vector<Sample> all = chattering(23'457, 17.3);
        const double t0 = 13.4567, t1 = t0 + 10.0;
        std::vector<Sample> s;
        for (const Sample& x : all)
            if (x.t >= t0) s.push_back(x);
        for (int columns : {1, 100, 173, 640}) {
            const SampleValue both[] = {e0, tau1};
            const auto pts = sa::ui::decimateMinMax(s, both, t0, t1, columns);
            QCOMPARE(pts.size(), std::size_t(2));
            QCOMPARE(pts[0], oracle(s, e0, t0, t1, columns));
            QCOMPARE(pts[1], oracle(s, tau1, t0, t1, columns));
            // One value at a time gives the same curves.
            QCOMPARE(sa::ui::decimateMinMax(s, e0, t0, t1, columns), pts[0]);
            QCOMPARE(sa::ui::decimateMinMax(s, tau1, t0, t1, columns), pts[1]);
        }
    }

    void keepsEveryColumnsExtremesAndCapsTheCount() {
        const std::vector<Sample> s = chattering(60'000, 41.2345);  // a full 60 s window
        const double t0 = 0.0, t1 = 60.0;
        const int columns = 300;
        const auto pts = sa::ui::decimateMinMax(s, tau1, t0, t1, columns);
        QVERIFY2(pts.size() <= 2 * (columns + 1), qPrintable(QString::number(pts.size())));
        QVERIFY(pts.size() >= columns);  // every column is populated at 1 kHz
        // Each column's min and max, found by scanning every sample, are plotted.
        auto column = [&](double t) { return std::floor(t * (columns / (t1 - t0))); };
        for (int c = 0; c < columns; ++c) {
            double lo = 1e300, hi = -1e300;
            for (const Sample& x : s)
                if (column(x.t) == c) lo = std::min(lo, tau1(x)), hi = std::max(hi, tau1(x));
            bool haveLo = false, haveHi = false;
            for (const QPointF& p : pts) {
                if (column(p.x()) != c) continue;
                haveLo |= p.y() == lo;
                haveHi |= p.y() == hi;
            }
            QVERIFY2(haveLo && haveHi, qPrintable(QString("column %1").arg(c)));
        }
        // The one-sample spike survives 200:1 decimation.
        bool spike = false;
        for (const QPointF& p : pts) spike |= p.y() == 1e3;
        QVERIFY(spike);
        // Every point is a sample, in strictly increasing time.
        for (qsizetype i = 0; i < pts.size(); ++i) {
            const auto k = static_cast<std::size_t>(std::lround(pts[i].x() * 1e3));
            QCOMPARE(pts[i], QPointF(s[k].t, tau1(s[k])));
            if (i > 0) QVERIFY(pts[i].x() > pts[i - 1].x());
        }
    }

    void scrollingKeepsTheColumns() {
        // Two frames of a 10 s window, 0.0123 s apart: the columns both frames see
        // in full are plotted identically, so the curve does not shimmer as it scrolls.
        const std::vector<Sample> all = chattering(30'000);
        const int columns = 250;
        const double width = 10.0 / columns;
        auto frame = [&](double t0) {
            std::vector<Sample> s;
            for (const Sample& x : all)
                if (x.t >= t0 && x.t <= t0 + 10.0) s.push_back(x);
            return sa::ui::decimateMinMax(s, e0, t0, t0 + 10.0, columns);
        };
        const QList<QPointF> a = frame(12.0), b = frame(12.0123);
        auto inner = [&](const QList<QPointF>& pts) {
            QList<QPointF> out;
            for (const QPointF& p : pts)
                if (p.x() >= 13.0 && p.x() < 13.0 + 200 * width) out.append(p);
            return out;
        };
        QVERIFY(inner(a).size() >= 200);
        QCOMPARE(inner(a), inner(b));
    }

    void fewSamplesPassThrough() {
        std::vector<Sample> s(5);
        for (int i = 0; i < 5; ++i) s[i].t = i, s[i].q[1] = i * i;
        const auto pts = sa::ui::decimateMinMax(
            s, [](const Sample& x) { return x.q[1]; }, 0, 4, 10);
        QCOMPARE(pts.size(), 5);
        QCOMPARE(pts[3], QPointF(3, 9));
    }

    void degenerateInputs() {
        const std::vector<Sample> s = chattering(1000);
        // An empty or reversed window cannot be split into columns: every sample.
        QCOMPARE(sa::ui::decimateMinMax(s, e0, 1.0, 1.0, 10).size(), 1000);
        QCOMPARE(sa::ui::decimateMinMax(s, e0, 2.0, 1.0, 10).size(), 1000);
        // No column count is taken as one column: at most two per touched column.
        QVERIFY(sa::ui::decimateMinMax(s, e0, 0.0, 1.0, 0).size() <= 4);
        QVERIFY(sa::ui::decimateMinMax(s, e0, 0.0, 1.0, -3).size() <= 4);
        // No samples, no points; no values, no curves.
        QVERIFY(sa::ui::decimateMinMax({}, e0, 0.0, 1.0, 10).isEmpty());
        QVERIFY(sa::ui::decimateMinMax(s, std::span<const SampleValue>(), 0.0, 1.0, 10).empty());
    }

    // Frame after frame of a growing run, the cache plots exactly what a fresh decimation
    // of the window plots: through appends of every size, the window scrolling, a change
    // of column count, a cursor moving the window back, a reset, and a low rate.
    void cacheEqualsAFreshDecimation() {
        const std::vector<Sample> all = chattering(40'000, 23.4567);
        const SampleValue both[] = {e0, tau1};
        sa::ui::DecimationCache cache(both);
        std::vector<Sample> history;
        std::uint64_t generation = 1;
        const double window = 10.0;
        int columns = 173;
        std::size_t next = 0, frames = 0;
        const std::size_t batches[] = {1, 17, 250, 3, 16, 1000, 33, 7};
        auto frame = [&](double t0, double t1) {
            const auto from = std::lower_bound(history.begin(), history.end(), t0,
                                               [](const Sample& x, double t) { return x.t < t; });
            const std::span<const Sample> shown(from, history.end());
            const auto fresh = sa::ui::decimateMinMax(shown, both, t0, t1, columns);
            const auto cached = cache.decimate(history, generation, t0, t1, columns);
            QCOMPARE(cached.size(), fresh.size());
            for (std::size_t k = 0; k < fresh.size(); ++k) QCOMPARE(cached[k], fresh[k]);
            ++frames;
        };
        for (std::size_t b = 0; next < all.size(); ++b) {
            const std::size_t n = std::min(batches[b % 8], all.size() - next);
            history.insert(history.end(), all.begin() + long(next), all.begin() + long(next + n));
            next += n;
            const double t1 = std::max(history.back().t, window);
            frame(t1 - window, t1);
            if (b == 60) columns = 250;               // the chart was resized
            if (b == 90) frame(3.21, 3.21 + window);  // a cursor, back in time
            if (b == 120) {                           // a reset: the run starts again
                history.clear();
                ++generation;
                next = 0;
            }
            if (QTest::currentTestFailed()) return;
        }
        QVERIFY(frames > 200);
        // A run at 100 Hz: columns narrower than a control period, most of them empty.
        std::vector<Sample> slow;
        for (const Sample& x : all)
            if (std::lround(x.t * 1e3) % 10 == 0) slow.push_back(x);
        history.clear();
        ++generation;
        columns = 3000;
        for (const Sample& x : slow) {
            history.push_back(x);
            if (history.size() % 37 == 0) {
                const double t1 = std::max(history.back().t, window);
                frame(t1 - window, t1);
                if (QTest::currentTestFailed()) return;
            }
        }
    }

    // What makes the cache worth having: a frame after a small append reads the new
    // samples and the window's first column, not the whole window.
    void aFrameReadsOnlyWhatIsNew() {
        const std::vector<Sample> all = chattering(60'000);
        const SampleValue one[] = {e0};
        sa::ui::DecimationCache cache(one);
        std::vector<Sample> history(all.begin(), all.begin() + 50'000);
        (void)cache.decimate(history, 1, 40.0, 50.0, 400);  // the first frame reads it all
        QVERIFY(cache.scanned() >= 10'000);
        history.insert(history.end(), all.begin() + 50'000, all.begin() + 50'016);
        (void)cache.decimate(history, 1, 40.016, 50.016, 400);
        // 16 new samples, the first (cut) column of 25 and the open column before them.
        QVERIFY2(cache.scanned() <= 16 + 2 * 25, qPrintable(QString::number(cache.scanned())));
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
