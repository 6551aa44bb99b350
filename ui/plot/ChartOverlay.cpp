// ChartPanel's frames of several runs at once, and the timeline's cursor.
#include <QGridLayout>
#include <algorithm>
#include <cmath>
#include <limits>

#include "control/ControllerRegistry.h"
#include "control/SurfaceCurve.h"
#include "plot/ChartPanel.h"
#include "plot/Decimate.h"

namespace sa::ui {

namespace {

const QColor kJoint1(0x1f, 0x77, 0xb4);
const QColor kJoint2(0xd6, 0x27, 0x28);
const QColor kReference(0x60, 0x60, 0x60);
// Over several runs the positions chart's base series 0 and 1 key the joints' line styles
// and hold no points; 2 and 3 hold the references.
constexpr std::size_t kOverlayReference = 2;
constexpr int kColumnPixels = 2;

// The two joints' values each chart draws.
struct JointValues {
    SampleValue x1 = nullptr, x2 = nullptr;  // the phase plane's x (e); null: time
    SampleValue y1, y2;
};

JointValues valuesOf(ChartPanel::Chart c) {
    switch (c) {
        case ChartPanel::Positions:
            return {nullptr, nullptr, [](const Sample& s) { return s.q[0]; },
                    [](const Sample& s) { return s.q[1]; }};
        case ChartPanel::Errors:
            return {nullptr, nullptr, [](const Sample& s) { return s.e[0]; },
                    [](const Sample& s) { return s.e[1]; }};
        case ChartPanel::Torques:
            return {nullptr, nullptr, [](const Sample& s) { return s.tau[0]; },
                    [](const Sample& s) { return s.tau[1]; }};
        case ChartPanel::Sliding:
            return {nullptr, nullptr, [](const Sample& s) { return s.s[0]; },
                    [](const Sample& s) { return s.s[1]; }};
        case ChartPanel::Phase:
            return {[](const Sample& s) { return s.e[0]; }, [](const Sample& s) { return s.e[1]; },
                    [](const Sample& s) { return s.de[0]; },
                    [](const Sample& s) { return s.de[1]; }};
        default:
            return {nullptr, nullptr, [](const Sample& s) { return s.stateNorm[0]; },
                    [](const Sample& s) { return s.stateNorm[1]; }};
    }
}

AxisRanges fitAll(const std::vector<QList<QPointF>>& curves) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo, xlo = lo, xhi = -lo;
    for (const auto& c : curves)
        for (const QPointF& p : c) {
            lo = std::min(lo, p.y()), hi = std::max(hi, p.y());
            xlo = std::min(xlo, p.x()), xhi = std::max(xhi, p.x());
        }
    auto pad = [](double& a, double& b) {
        if (!std::isfinite(a) || !std::isfinite(b)) {
            a = -1.0, b = 1.0;
            return;
        }
        const double m = b - a > 1e-9 ? 0.05 * (b - a) : 0.5 * std::max(1e-3, std::abs(a));
        a -= m, b += m;
    };
    pad(lo, hi);
    pad(xlo, xhi);
    return {xlo, xhi, lo, hi};
}

// The base curves' names and colours, as the constructor gave them (one run).
struct BaseLook {
    const char* name;
    QColor colour;
    Qt::PenStyle style;
};

}  // namespace

int ChartPanel::overlaySeries(Chart c, int k, int j) const {
    return overlayFirst_.at(std::size_t(c)) + 2 * k + j;
}

void ChartPanel::setCursor(double t) {
    cursor_ = t;
}

void ChartPanel::addCursor(std::vector<QList<QPointF>>& curves, int c, const AxisRanges& r) const {
    const auto i = std::size_t(cursorSeries_.at(std::size_t(c)));
    if (c == Phase || !std::isfinite(cursor_) || i >= curves.size()) return;
    curves[i] = {{cursor_, r.y0}, {cursor_, r.y1}};
}

void ChartPanel::styleFor(std::span<const RunCurves> runs) {
    const bool overlay = runs.size() > 1;
    QStringList look;
    for (const RunCurves& r : runs) look << r.name << r.colour.name();
    if (overlay == overlay_ && (!overlay || look == overlayLook_)) return;
    overlay_ = overlay;
    overlayLook_ = look;
    static const char* titles[] = {"Joint positions",   "Tracking errors", "Torques",
                                   "Sliding variables", "Phase plane",     nullptr};
    for (int c = 0; c < ChartCount; ++c) {
        Plot& p = *plots_[std::size_t(c)];
        if (titles[c]) p.setTitle(tr(titles[c]));
        p.setLegendVisible(!overlay || c == Positions);
        const int base = c == Positions ? 4 : 2;
        for (int i = 0; i < base; ++i) {
            if (c == Positions) {
                static const BaseLook q[] = {{"q₁", kJoint1, Qt::SolidLine},
                                             {"q₁d", kJoint1.lighter(150), Qt::DashLine},
                                             {"q₂", kJoint2, Qt::SolidLine},
                                             {"q₂d", kJoint2.lighter(150), Qt::DashLine}};
                // Over several runs the joints are told apart by line style: the legend
                // (which wraps, where a title would be cut) keys them first, on the two
                // series that hold no points then, and the references follow.
                static const BaseLook key[] = {{"joint 1", kReference, Qt::SolidLine},
                                               {"joint 2", kReference, Qt::DashLine},
                                               {"reference", kReference, Qt::DotLine},
                                               {"reference", kReference, Qt::DotLine}};
                if (overlay)
                    p.setSeriesLook(i, tr(key[i].name), key[i].colour, key[i].style, i < 3);
                else
                    p.setSeriesLook(i, QString::fromUtf8(q[i].name), q[i].colour, q[i].style, true);
            } else {
                const QString name = QString::number(i + 1);
                p.setSeriesLook(i, name, i == 0 ? kJoint1 : kJoint2, Qt::SolidLine, !overlay);
            }
        }
        for (int k = 0; k < kMaxRuns; ++k)
            for (int j = 0; j < 2; ++j) {
                const bool used = overlay && k < int(runs.size());
                p.setSeriesLook(
                    overlaySeries(Chart(c), k, j), used ? runs[std::size_t(k)].name : QString(),
                    used ? runs[std::size_t(k)].colour : kReference,
                    j == 0 ? Qt::SolidLine : Qt::DashLine, used && j == 0 && c == Positions);
            }
    }
}

void ChartPanel::showRuns(std::span<const RunCurves> runs, double t0, double t1) {
    if (runs.size() > std::size_t(kMaxRuns)) runs = runs.first(std::size_t(kMaxRuns));
    styleFor(runs);
    keepCaches(runs);
    if (runs.size() <= 1) {
        showRun(runs.empty() ? RunCurves{} : runs.front(), t0, t1);
        return;
    }
    for (int c = 0; c < ChartCount; ++c) {
        if (c == State && !showsState()) continue;
        Plot& p = *plots_[std::size_t(c)];
        std::vector<QList<QPointF>> data(std::size_t(p.seriesCount()));
        const JointValues v = valuesOf(Chart(c));
        const int columns = std::max(100, int(p.plotWidth() * detail_) / kColumnPixels);
        // Live, the columns shared among the runs, so that a frame draws about as many points
        // as one run's (measured: a quarter each for seven runs cost p95 46 ms a frame); a
        // figure draws each run whole.
        const int perRun = figure_ ? columns : std::max(50, columns / int(runs.size()));
        for (std::size_t k = 0; k < runs.size(); ++k) {
            const auto s = runs[k].samples;
            const int i = overlaySeries(Chart(c), int(k), 0);
            if (v.x1) {
                const int width = int(p.widget()->width() * detail_);
                const int points =
                    figure_ ? std::max(200, width) : std::max(200, width) / int(runs.size()) + 50;
                data[std::size_t(i)] = decimateStride(s, v.x1, v.y1, points);
                data[std::size_t(i) + 1] = decimateStride(s, v.x2, v.y2, points);
            } else {
                const SampleValue both[] = {v.y1, v.y2};
                auto two = minMax(runs[k], c, both, t0, t1, perRun);
                data[std::size_t(i)] = std::move(two[0]);
                data[std::size_t(i) + 1] = std::move(two[1]);
            }
        }
        if (c == Positions) {
            const SampleValue refs[] = {[](const Sample& x) { return x.qd[0]; },
                                        [](const Sample& x) { return x.qd[1]; }};
            auto two = minMax(runs.front(), kReferenceKey, refs, t0, t1, perRun);
            data[kOverlayReference] = std::move(two[0]);
            data[kOverlayReference + 1] = std::move(two[1]);
        }
        if (c == Sliding) {
            data[kGuideSeries] = boundaryBand(t0, t1);
            showBand(runs.back().colour.isValid() ? runs.back().colour : kReference);
        }
        AxisRanges r = fitAll(data);
        if (c == Phase) data[kGuideSeries] = surface(r);
        if (c != Phase) r.x0 = t0, r.x1 = t1;
        addCursor(data, c, r);
        p.setFrame(data, r, c == Phase);
    }
}

}  // namespace sa::ui
