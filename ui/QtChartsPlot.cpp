// The Plot interface on Qt Charts; the only file that includes Qt Charts.
//
// What a live frame costs in Qt Charts, and so what this file avoids:
// - every axis range change recomputes the geometry of every non-empty series
//   on the chart (a path and its stroked outline, O(points)) and lays the axis'
//   labels out again (one rich-text layout per label);
// - a pen wider than 1 px is stroked as a polygon (joins, atan2) at every paint,
//   where a 1 px pen takes the raster engine's fast line drawer.
#include <QChart>
#include <QChartView>
#include <QCoreApplication>
#include <QGraphicsScene>
#include <QLineSeries>
#include <QPen>
#include <QValueAxis>
#include <algorithm>
#include <cmath>
#include <vector>

#include "Plot.h"

namespace sa::ui {

namespace {

// 1, 2, 2.5 or 5 × 10^k: the smallest such number not below x (x > 0).
double niceStep(double x) {
    const double z = std::pow(10.0, std::floor(std::log10(x)));
    for (double m : {1.0, 2.0, 2.5, 5.0})
        if (x <= m * z * (1 + 1e-9)) return m * z;
    return 10.0 * z;
}

// Tick-friendly axis for data in [lo, hi]: ticks every `step` (about four
// intervals over the data), ends rounded out to half steps.
struct NiceAxis {
    double min, max, step;
};
NiceAxis niceAxis(double lo, double hi) {
    if (!(hi > lo)) hi = lo + 1.0;
    const double step = niceStep((hi - lo) / 4.0);
    const double half = step / 2.0;
    return {std::floor(lo / half) * half, std::ceil(hi / half) * half, step};
}

// Pen width of the live curves: 1 px keeps the raster engine's fast line drawer
// (1.5 px measured ~1.5 ms more per frame, stroked as polygons).
constexpr double kPenWidth = 1.0;

class QtChartsPlot final : public Plot {
  public:
    QtChartsPlot(const QString& title, const QString& xLabel, const QString& yLabel,
                 QWidget* parent)
        : chart_(new QChart), view_(new QChartView(chart_, parent)) {
        chart_->setTitle(title);
        chart_->setAnimationOptions(QChart::NoAnimation);
        chart_->legend()->setAlignment(Qt::AlignTop);
        chart_->setMargins(QMargins(4, 4, 4, 4));
        x_ = new QValueAxis;
        y_ = new QValueAxis;
        x_->setTitleText(xLabel);
        y_->setTitleText(yLabel);
        for (QValueAxis* a : {x_, y_}) {
            a->setLabelFormat("%g");
            // Ticks at multiples of a round step, wherever the range ends: a scrolling
            // window keeps its labels (5, 7.5, 10, ...) instead of 5.0137, 7.5137, ...
            a->setTickType(QValueAxis::TicksDynamic);
            a->setTickAnchor(0.0);
            a->setTickInterval(0.25);  // for the default range [0, 1]
        }
        chart_->addAxis(x_, Qt::AlignBottom);
        chart_->addAxis(y_, Qt::AlignLeft);
        // Antialiased 1 px lines take the raster engine's fast (cosmetic) path too:
        // measured ~1-3 ms more per frame than aliased ones, for smooth curves. (At
        // 1.5 px antialiasing cost several times more.)
        view_->setRenderHint(QPainter::Antialiasing, true);
        view_->setMinimumSize(240, 160);
    }

    int addSeries(const QString& name, const QColor& color, bool dashed) override {
        auto* s = new QLineSeries;
        s->setName(name);
        QPen pen(color);
        pen.setWidthF(kPenWidth);
        if (dashed) pen.setStyle(Qt::DashLine);
        s->setPen(pen);
        s->setUseOpenGL(false);  // raster: offscreen runs and grabs need it (docs/model.md §5)
        chart_->addSeries(s);
        s->attachAxis(x_);
        s->attachAxis(y_);
        series_.push_back(s);
        return static_cast<int>(series_.size()) - 1;
    }

    void setPoints(int i, const QList<QPointF>& points) override { series_.at(i)->replace(points); }

    void setXRange(double min, double max, bool nice) override {
        if (nice) {
            applyNice(*x_, min, max);
        } else {
            setAxis(*x_, min, max, niceStep(std::max(max - min, 1e-12) / 4.0));
        }
    }
    void setYRange(double min, double max) override { applyNice(*y_, min, max); }

    void setFrame(std::span<const QList<QPointF>> curves, const AxisRanges& r,
                  bool niceX) override {
        // Empty series skip the geometry update a range change triggers, so the
        // curves are emptied first and each new one is computed once, by replace().
        for (QLineSeries* s : series_)
            if (s->count() > 0) s->replace(QList<QPointF>());
        setXRange(r.x0, r.x1, niceX);
        setYRange(r.y0, r.y1);
        for (std::size_t i = 0; i < series_.size() && i < curves.size(); ++i)
            series_[i]->replace(curves[i]);
    }

    void flushChanges() override {
        // The chart's own posted events (layout), then the scene's queued dirty-item
        // pass, which is what tells the view which part of it to repaint.
        QCoreApplication::sendPostedEvents(chart_);
        if (QGraphicsScene* scene = chart_->scene())
            QCoreApplication::sendPostedEvents(scene, QEvent::MetaCall);
    }

    [[nodiscard]] AxisRanges ranges() const override {
        return {x_->min(), x_->max(), y_->min(), y_->max()};
    }
    [[nodiscard]] int plotWidth() const override {
        const int w = qRound(chart_->plotArea().width());
        return w > 0 ? w : view_->width();
    }
    [[nodiscard]] qsizetype pointCount(int i) const override { return series_.at(i)->count(); }
    [[nodiscard]] QList<QPointF> points(int i) const override { return series_.at(i)->points(); }
    [[nodiscard]] int seriesCount() const override { return static_cast<int>(series_.size()); }
    [[nodiscard]] QString title() const override { return chart_->title(); }
    [[nodiscard]] QWidget* widget() override { return view_; }

  private:
    // Only what changed, each change being a relayout; a finer step after the range
    // has narrowed and a coarser one before it widens, so no layout sees many ticks.
    static void setAxis(QValueAxis& a, double min, double max, double step) {
        const bool finer = step < a.tickInterval();
        if (!finer && a.tickInterval() != step) a.setTickInterval(step);
        if (a.min() != min || a.max() != max) a.setRange(min, max);
        if (finer) a.setTickInterval(step);
    }
    // Rounds [min, max] to a tick-friendly axis. The rounded ends change only when
    // the data crosses a half step, so most frames leave the axis as it is (each
    // change lays it out again).
    static void applyNice(QValueAxis& a, double min, double max) {
        const NiceAxis n = niceAxis(min, max);
        setAxis(a, n.min, n.max, n.step);
    }

    QChart* chart_;  // owned by view_
    QChartView* view_;
    QValueAxis* x_ = nullptr;
    QValueAxis* y_ = nullptr;
    std::vector<QLineSeries*> series_;
};

}  // namespace

std::unique_ptr<Plot> makePlot(const QString& title, const QString& xLabel, const QString& yLabel,
                               QWidget* parent) {
    return std::make_unique<QtChartsPlot>(title, xLabel, yLabel, parent);
}

}  // namespace sa::ui
