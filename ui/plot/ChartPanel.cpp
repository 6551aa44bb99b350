#include "plot/ChartPanel.h"

#include <QGridLayout>
#include <algorithm>
#include <cmath>
#include <limits>

#include "control/ControllerRegistry.h"
#include "control/SurfaceCurve.h"
#include "plot/Decimate.h"

namespace sa::ui {

namespace {

const QColor kJoint1(0x1f, 0x77, 0xb4);
const QColor kJoint2(0xd6, 0x27, 0x28);
const QColor kGuide(0x70, 0x70, 0x70);  // the surface and the boundary layer
// The band ±φ's fill: seen through several runs' curves, which stay readable over it.
constexpr double kBandAlpha = 0.22;

// Pixels per min/max column of the time charts.
constexpr int kColumnPixels = 2;

// The padded extent of the curves' y (and x) values; a flat curve gets a small span.
AxisRanges fit(const std::vector<QList<QPointF>>& curves) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    double xlo = lo, xhi = -lo;
    for (const auto& c : curves)
        for (const QPointF& p : c) {
            lo = std::min(lo, p.y());
            hi = std::max(hi, p.y());
            xlo = std::min(xlo, p.x());
            xhi = std::max(xhi, p.x());
        }
    auto pad = [](double& a, double& b) {
        if (!std::isfinite(a) || !std::isfinite(b)) {
            a = -1.0;
            b = 1.0;
            return;
        }
        const double m = b - a > 1e-9 ? 0.05 * (b - a) : 0.5 * std::max(1e-3, std::abs(a));
        a -= m;
        b += m;
    };
    pad(lo, hi);
    pad(xlo, xhi);
    return {xlo, xhi, lo, hi};
}

}  // namespace

ChartPanel::ChartPanel(QWidget* parent) : QWidget(parent) {
    const QString t = tr("t [s]");
    plots_.push_back(makePlot(tr("Joint positions"), t, tr("q [rad]"), this));
    plots_.push_back(makePlot(tr("Tracking errors"), t, tr("e [rad]"), this));
    plots_.push_back(makePlot(tr("Torques"), t, tr("Γ [N·m]"), this));
    plots_.push_back(makePlot(tr("Sliding variables"), t, tr("S"), this));
    plots_.push_back(makePlot(tr("Phase plane"), tr("e [rad]"), tr("ė [rad/s]"), this));
    plots_.push_back(makePlot(tr("Controller state"), t, tr("norm"), this));
    Plot& q = *plots_[Positions];
    q.addSeries("q₁", kJoint1);
    q.addSeries("q₁d", kJoint1.lighter(150), true);
    q.addSeries("q₂", kJoint2);
    q.addSeries("q₂d", kJoint2.lighter(150), true);
    for (Chart c : {Errors, Torques, Sliding, Phase, State}) {
        plots_[c]->addSeries("1", kJoint1);  // the joints, as in the other charts' legends
        plots_[c]->addSeries("2", kJoint2);
    }
    // What a lecturer points at: the band the boundary layer allows, the surface itself.
    plots_[Sliding]->addSeries(tr("±φ"), kGuide, true);
    plots_[Phase]->addSeries(tr("S = 0"), kGuide, true);
    // The timeline's cursor, then two curves per run slot for overlays (after the curves
    // above, so that their indices stay what they are for one run).
    for (auto& p : plots_) {
        cursorSeries_.push_back(p->addSeries(tr("cursor"), kGuide, false));
        p->setSeriesLook(cursorSeries_.back(), tr("cursor"), kGuide, Qt::SolidLine, false);
    }
    for (auto& p : plots_) {
        overlayFirst_.push_back(p->seriesCount());
        for (int k = 0; k < kMaxRuns; ++k)
            for (int j = 0; j < 2; ++j) {
                const int i = p->addSeries(QString(), kGuide, j == 1);
                p->setSeriesLook(i, QString(), kGuide, j == 1 ? Qt::DashLine : Qt::SolidLine,
                                 false);
            }
    }
    relayout();
}

ChartPanel::~ChartPanel() = default;

const char* ChartPanel::stem(Chart c) {
    static const char* names[] = {"positions", "errors", "torques", "sliding", "phase", "state"};
    return names[c];
}

void ChartPanel::showSamples(std::span<const Sample> samples, double t0, double t1) {
    showRun(RunCurves{samples, QColor(), QString()}, t0, t1);
}

std::vector<QList<QPointF>> ChartPanel::minMax(const RunCurves& run, int key,
                                               std::span<const SampleValue> values, double t0,
                                               double t1, int columns) {
    if (run.generation == 0) return decimateMinMax(run.samples, values, t0, t1, columns);
    auto [it, added] = caches_.try_emplace({run.id, key}, values);
    return it->second.decimate(run.whole, run.generation, t0, t1, columns);
}

void ChartPanel::keepCaches(std::span<const RunCurves> runs) {
    for (auto it = caches_.begin(); it != caches_.end();) {
        const bool drawn = std::any_of(runs.begin(), runs.end(), [&](const RunCurves& r) {
            return r.generation != 0 && r.id == it->first.first;
        });
        it = drawn ? std::next(it) : caches_.erase(it);
    }
}

void ChartPanel::showRun(const RunCurves& run, double t0, double t1) {
    const std::span<const Sample> samples = run.samples;
    // A min/max pair per 2-px column of each chart's plot area: as many points as
    // the line has pixels, which is what Qt Charts can replace and draw at 30+
    // frames per second, and every column's extremes stay visible.
    auto columns = [&](Chart c) {
        return std::max(100, int(plots_[c]->plotWidth() * detail_) / kColumnPixels);
    };
    static constexpr SampleValue kPositions[] = {
        [](const Sample& s) { return s.q[0]; }, [](const Sample& s) { return s.qd[0]; },
        [](const Sample& s) { return s.q[1]; }, [](const Sample& s) { return s.qd[1]; }};
    // Errors, torques and S: the three small charts share a width, so one pass
    // over the samples serves their six curves.
    static constexpr SampleValue kSmall[] = {
        [](const Sample& s) { return s.e[0]; },   [](const Sample& s) { return s.e[1]; },
        [](const Sample& s) { return s.tau[0]; }, [](const Sample& s) { return s.tau[1]; },
        [](const Sample& s) { return s.s[0]; },   [](const Sample& s) { return s.s[1]; }};
    std::vector<QList<QPointF>> data[ChartCount];
    data[Positions] = minMax(run, kPositionsKey, kPositions, t0, t1, columns(Positions));
    const int small = std::min({columns(Errors), columns(Torques), columns(Sliding)});
    std::vector<QList<QPointF>> six = minMax(run, kSmallKey, kSmall, t0, t1, small);
    for (int c = Errors, k = 0; c <= Sliding; ++c, k += 2)
        data[c] = {std::move(six[k]), std::move(six[k + 1])};
    const int phasePoints = std::max(200, int(plots_[Phase]->widget()->width() * detail_));
    data[Phase] = {decimateStride(
                       samples, [](const Sample& s) { return s.e[0]; },
                       [](const Sample& s) { return s.de[0]; }, phasePoints),
                   decimateStride(
                       samples, [](const Sample& s) { return s.e[1]; },
                       [](const Sample& s) { return s.de[1]; }, phasePoints)};
    static constexpr SampleValue kState[] = {[](const Sample& s) { return s.stateNorm[0]; },
                                             [](const Sample& s) { return s.stateNorm[1]; }};
    if (showsState()) data[State] = minMax(run, kStateKey, kState, t0, t1, columns(State));
    data[Sliding].push_back(boundaryBand(t0, t1));
    showBand(kGuide);
    data[Phase].push_back({});
    for (int c = 0; c < ChartCount; ++c) {
        if (c == State && !showsState()) continue;
        AxisRanges r = fit(data[c]);
        if (c == Phase) data[Phase].back() = surface(r);
        if (c != Phase) r.x0 = t0, r.x1 = t1;
        data[c].resize(std::size_t(plots_[c]->seriesCount()));
        addCursor(data[c], c, r);
        plots_[c]->setFrame(data[c], r, c == Phase);
    }
}

bool ChartPanel::hasBoundaryLayer() const {
    return law_.controller.switching != SwitchingKind::Sign &&
           law_.controller.kind != ControllerKind::Ctc;
}

QList<QPointF> ChartPanel::boundaryBand(double t0, double t1) const {
    // The outline of a band: +φ across the window, then −φ back (the two joining segments
    // lie on the chart's edges).
    const double phi = law_.controller.boundaryLayer;
    if (!hasBoundaryLayer()) return {};
    return {{t0, phi}, {t1, phi}, {t1, -phi}, {t0, -phi}, {t0, phi}};
}

void ChartPanel::showBand(const QColor& colour) {
    Plot& p = *plots_[Sliding];
    QColor fill = colour;
    fill.setAlphaF(kBandAlpha);
    const double phi = law_.controller.boundaryLayer;
    p.setBand(hasBoundaryLayer() ? PlotBand{-phi, phi, fill} : PlotBand{});
    if (colour == bandColour_) return;
    bandColour_ = colour;
    // Dash-dotted: neither a joint's solid nor its dashed curve.
    p.setSeriesLook(kGuideSeries, tr("±φ"), colour, Qt::DashDotLine, true);
}

QList<QPointF> ChartPanel::surface(const AxisRanges& r) const {
    // Over the plane as shown, clipped to it: it never widens the axes.
    const double limit = std::max(std::abs(r.y0), std::abs(r.y1));
    QList<QPointF> out;
    for (const auto& [e, de] :
         surfaceCurve(controllerEntry(law_.controller.kind), law_, r.x0, r.x1, 121, limit))
        out.append(QPointF(e, de));
    return out;
}

void ChartPanel::clear() {
    for (auto& p : plots_) {
        for (int i = 0; i < p->seriesCount(); ++i) p->setPoints(i, {});
        p->setBand({});
    }
}

void ChartPanel::setFigureDetail(double k) {
    figure_ = true;
    detail_ = std::max(1.0, k);
}

void ChartPanel::setLaw(const ControlParams& p) {
    law_ = p;
}

void ChartPanel::setStateName(const QString& name) {
    if (name == stateName_) return;
    stateName_ = name;
    plots_[State]->setTitle(name);
    relayout();
    if (name.isEmpty())
        for (int i = 0; i < plots_[State]->seriesCount(); ++i) plots_[State]->setPoints(i, {});
}

void ChartPanel::setMarks(std::span<const PlotMark> marks) {
    for (int c = 0; c < ChartCount; ++c)
        if (c != Phase) plots_[std::size_t(c)]->setMarks(marks);
}

void ChartPanel::setStyle(double textPixels, double lineWidth) {
    for (auto& p : plots_) p->setStyle(textPixels, lineWidth);
    relayout();  // the rows' least height follows the text
    updateGeometry();
}

void ChartPanel::setWanted(Chart c, bool on) {
    wanted_.at(c) = on;
    if (on) {
        priority_.erase(std::find(priority_.begin(), priority_.end(), int(c)));
        priority_.insert(priority_.begin(), int(c));
    }
    relayout();
}

void ChartPanel::setFitRows(bool on) {
    fitRows_ = on;
    relayout();
    updateGeometry();
}

bool ChartPanel::shown(Chart c) const {
    return std::any_of(placed_.begin(), placed_.end(),
                       [c](const ChartPlace& p) { return p.chart == c; });
}

std::vector<ChartPanel::Chart> ChartPanel::crowdedOut() const {
    std::vector<Chart> out;
    for (int c : priority_)
        if (wanted_[c] && (c != State || showsState()) && !shown(Chart(c))) out.push_back(Chart(c));
    return out;
}

namespace {
constexpr int kSpacing = 2;
}  // namespace

// One row when the panel fits its rows to its height; else the grid's, all rows.
QSize ChartPanel::minimumSizeHint() const {
    if (!fitRows_) return QWidget::minimumSizeHint();
    int w = 0, h = 0;
    for (const auto& p : plots_) {
        w = std::max(w, p->widget()->minimumWidth());
        h = std::max(h, p->widget()->minimumHeight());
    }
    return {2 * w + kSpacing, h};
}

void ChartPanel::resizeEvent(QResizeEvent* e) {
    QWidget::resizeEvent(e);
    if (fitRows_) relayout();
}

void ChartPanel::relayout() {
    std::vector<int> wanted;
    for (int c : priority_)
        if (wanted_[c] && (c != State || showsState())) wanted.push_back(c);
    int rowHeight = 0;
    for (const auto& p : plots_) rowHeight = std::max(rowHeight, p->widget()->minimumHeight());
    const int rows = fitRows_ ? rowsThatFit(height(), rowHeight, kSpacing) : 0;
    // Positions (with the law's state beside them) across the top; errors, torques, S
    // and the phase plane below.
    static constexpr int kLayout[] = {Positions, State, Errors, Torques, Sliding, Phase};
    std::vector<ChartPlace> places = placeCharts(kLayout, wanted, rows);
    if (places == placed_ && layout()) return;
    placed_ = std::move(places);
    // A new grid: the old one's empty rows and columns would keep their spacing.
    delete layout();
    auto* grid = new QGridLayout(this);
    grid->setContentsMargins(0, 0, 0, 0);
    grid->setSpacing(kSpacing);
    for (int k = 0; k < 2; ++k) grid->setColumnStretch(k, 1);  // two columns of one width
    for (int c = 0; c < ChartCount; ++c) plots_[c]->widget()->setVisible(shown(Chart(c)));
    for (const ChartPlace& p : placed_)
        grid->addWidget(plots_[p.chart]->widget(), p.row, p.column, 1, p.columnSpan);
    emit shownChanged();
}

void ChartPanel::flushChanges() {
    for (auto& p : plots_) p->flushChanges();
}

qsizetype ChartPanel::totalPoints() const {
    qsizetype n = 0;
    for (const auto& p : plots_)
        for (int i = 0; i < p->seriesCount(); ++i) n += p->pointCount(i);
    return n;
}

}  // namespace sa::ui
