// The samples `run --plots` keeps while a run streams: bounded by the figure, and
// drawing the same min/max curve as the whole run.
#include <QTest>

#include <cmath>
#include <vector>

#include "plot/Decimate.h"
#include "plot/PlotSamples.h"

using sa::Sample;

namespace {

// A chattering run at 1 kHz: sines with spikes on different joints and quantities.
Sample at(long i) {
    Sample s;
    s.t = static_cast<double>(i) * 1e-3;
    s.q = {std::sin(s.t), std::cos(0.7 * s.t)};
    s.qd = {std::sin(s.t + 0.1), std::cos(0.7 * s.t + 0.1)};
    s.e = {0.01 * std::sin(13.0 * s.t) + ((i % 7 == 0) ? 0.003 : 0.0), 0.02 * std::cos(s.t)};
    s.tau = {std::cos(11.0 * s.t) * 20.0 - ((i % 5 == 0) ? 4.0 : 0.0), std::sin(3.0 * s.t)};
    s.s = {std::sin(29.0 * s.t), (i % 3 == 0) ? 0.5 : -0.5};
    return s;
}

}  // namespace

class TestPlotSamples : public QObject {
    Q_OBJECT
  private slots:
    void memoryIsBoundedByTheFigure() {
        // 200 s at 1 kHz: 200,000 samples in, at most 21 per bucket kept.
        sa::ui::PlotSamples kept(200.0, 256);
        for (long i = 0; i < 200'000; ++i) kept.add(at(i));
        const auto out = kept.samples();
        QCOMPARE(kept.added(), 200'000L);
        QVERIFY2(out.size() <= 256u * 21u, qPrintable(QString::number(out.size())));
        for (std::size_t i = 1; i < out.size(); ++i) QVERIFY(out[i - 1].t < out[i].t);
    }

    void drawsTheCurveOfTheWholeRun() {
        // Columns that are whole numbers of buckets: every column's extremes are kept,
        // so min/max decimation of the kept samples equals that of all of them.
        const long n = 20'000;
        const double duration = 20.0;
        std::vector<Sample> all;
        sa::ui::PlotSamples kept(duration, 2048);
        for (long i = 0; i < n; ++i) {
            all.push_back(at(i));
            kept.add(all.back());
        }
        const auto few = kept.samples();
        QVERIFY(few.size() < all.size());
        const sa::ui::SampleValue values[] = {
            [](const Sample& s) { return s.q[0]; },   [](const Sample& s) { return s.qd[1]; },
            [](const Sample& s) { return s.e[0]; },   [](const Sample& s) { return s.e[1]; },
            [](const Sample& s) { return s.tau[0]; }, [](const Sample& s) { return s.s[1]; }};
        for (const int columns : {256, 512}) {
            const auto whole = sa::ui::decimateMinMax(all, values, 0.0, duration, columns);
            const auto part = sa::ui::decimateMinMax(few, values, 0.0, duration, columns);
            for (std::size_t v = 0; v < whole.size(); ++v) QCOMPARE(part[v], whole[v]);
        }
    }

    void emptyAndDegenerate() {
        QVERIFY(sa::ui::PlotSamples(10.0).samples().empty());
        sa::ui::PlotSamples zero(0.0, 16);  // all in one bucket, still its extremes
        for (long i = 0; i < 100; ++i) zero.add(at(i));
        QVERIFY(!zero.samples().empty() && zero.samples().size() <= 21u);
    }
};

QTEST_GUILESS_MAIN(TestPlotSamples)
#include "test_plot_samples.moc"
