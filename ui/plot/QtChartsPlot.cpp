// The Plot interface on Qt Charts; the only file that includes Qt Charts.
//
// What a live frame costs in Qt Charts, and so what this file avoids:
// - every axis range change recomputes the geometry of every non-empty series
//   on the chart (a path and its stroked outline, O(points)) and lays the axis'
//   labels out again (one rich-text layout per label);
// - a pen wider than 1 px is stroked as a polygon (joins, atan2) at every paint,
//   where a 1 px pen takes the raster engine's fast line drawer.
//
// - a series recomputes a stroked outline of its curve (for hit testing) at every
//   change and draws its curve one segment at a time.
// The curves are therefore drawn by one item of the project's own over the plot
// area (PlotCurves); each series stays, empty, for its legend marker.
//
// The ticks are the project's own (NiceTicks.h), shown through QCategoryAxis with
// each label on its value: QValueAxis sums its tick interval from the axis' end and
// prints the noise (-2.77556e-17 for zero), and it puts more labels on a narrow axis
// than fit there, so Qt Charts elides them (-0.…).
#include <QCategoryAxis>
#include <QChart>
#include <QChartView>
#include <QCoreApplication>
#include <QFontMetricsF>
#include <QGraphicsItem>
#include <QGraphicsLayout>
#include <QGraphicsScene>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QPen>
#include <algorithm>
#include <cmath>
#include <vector>

#include "plot/MarkItems.h"
#include "plot/NiceTicks.h"
#include "plot/Plot.h"
#include "plot/PlotCurves.h"
#include "plot/WrappedLegend.h"

namespace sa::ui {

namespace {

// Qt Charts gives each label an equal share of its axis, less this padding on
// either side (ChartAxisElement::labelPadding), and elides what does not fit; a few
// px more cover its text items' margins.
constexpr double kLabelPadding = 4.0;
constexpr double kLabelSlack = 3.0;
// A chart's least height, px, from the line height of its label font. Qt Charts gives
// the x axis (its labels and title) at most 40 % of what the title and legend leave, and
// elides its labels below that, so the least height grows about linearly with the line:
// measured thresholds 168 px at 12 px text (14 px lines) and 244 px at 20 px (23.3 px
// lines); these constants keep ~10 px above them from 12 px to 34 px text.
constexpr double kLeastLines = 8.2, kLeastExtra = 64.0;
// The least width: never below kLeastWidth px, never above kMostLeastLines lines; the
// legend's marker and gaps per name, lines; the share of the width an axis may take (Qt
// Charts' own); a y label as wide as the ticks' labels come ("−0.0015").
constexpr int kLeastWidth = 240;
constexpr double kMostLeastLines = 14.0, kLegendEntryLines = 1.6, kAxisShare = 0.4;
const QString kWidestYLabel = QStringLiteral("\u22120.0015");
// Pen width of the live curves: 1 px keeps the raster engine's fast line drawer
// (1.5 px measured ~1.5 ms more per frame, stroked as polygons).
constexpr double kPenWidth = 1.0;
// Qt Charts stacks its grid at z 2, its axis lines at 3, its series at 4 and its
// legend at 5: the grid and the curves go where its own would.
constexpr double kGridZ = 2.0, kCurvesZ = 4.5;

using Axis = QCategoryAxis;

class QtChartsPlot final : public Plot {
  public:
    QtChartsPlot(const QString& title, const QString& xLabel, const QString& yLabel,
                 QWidget* parent)
        : chart_(new QChart),
          view_(new QChartView(chart_, parent)),
          grid_(new PlotCurves(chart_)),
          curves_(new PlotCurves(chart_)),
          marks_(chart_),
          legend_(chart_) {
        grid_->setZValue(kGridZ);
        curves_->setZValue(kCurvesZ);
        chart_->setTitle(title);
        chart_->setAnimationOptions(QChart::NoAnimation);
        chart_->legend()->setAlignment(Qt::AlignTop);
        // The frame around the chart's background: room the axes' labels need more.
        chart_->layout()->setContentsMargins(0, 0, 0, 0);
        chart_->setBackgroundRoundness(0);
        x_.axis = new Axis;
        y_.axis = new Axis;
        x_.horizontal = true;
        x_.axis->setTitleText(xLabel);
        y_.axis->setTitleText(yLabel);
        for (Axis* a : {x_.axis, y_.axis}) {
            a->setLabelsPosition(QCategoryAxis::AxisLabelsPositionOnValue);
            a->setRange(0.0, 1.0);
            a->setGridLineVisible(false);  // drawn by grid_
        }
        chart_->addAxis(x_.axis, Qt::AlignBottom);
        chart_->addAxis(y_.axis, Qt::AlignLeft);
        // A label's share of the axis changes with the plot area (a resize, the other
        // axis' labels growing): the ticks are chosen again then.
        QObject::connect(chart_, &QChart::plotAreaChanged, chart_, [this] {
            fit(x_);
            fit(y_);
            placeCurves();
            placeMarks();
            legend_.place(margins_.left(), margins_.bottom());
        });
        // A legend that no longer fits its row wraps, and back.
        QObject::connect(chart_, &QGraphicsWidget::geometryChanged, chart_,
                         [this] { showLegend(); });
        fit(x_);
        fit(y_);
        // Antialiased 1 px lines take the raster engine's fast (cosmetic) path too:
        // measured ~1-3 ms more per frame than aliased ones, for smooth curves. (At
        // 1.5 px antialiasing cost several times more.)
        view_->setRenderHint(QPainter::Antialiasing, true);
        setStyle(QFontInfo(view_->font()).pixelSize(), kPenWidth);
    }

    int addSeries(const QString& name, const QColor& color, bool dashed) override {
        auto* s = new QLineSeries;
        s->setName(name);
        QPen pen(color);
        pen.setWidthF(lineWidth_);
        if (dashed) pen.setStyle(Qt::DashLine);
        s->setPen(pen);
        pens_.push_back(pen);
        s->setUseOpenGL(false);  // raster: offscreen runs and grabs need it (docs/model.md §5)
        chart_->addSeries(s);
        s->attachAxis(x_.axis);
        s->attachAxis(y_.axis);
        series_.push_back(s);
        inLegend_.push_back(true);
        curves_->add(pen);
        return static_cast<int>(series_.size()) - 1;
    }

    void setSeriesLook(int i, const QString& name, const QColor& color, Qt::PenStyle style,
                       bool inLegend) override {
        QLineSeries* s = series_.at(std::size_t(i));
        QPen pen(color);
        pen.setWidthF(lineWidth_);
        pen.setStyle(style);
        pens_[std::size_t(i)] = pen;
        s->setPen(pen);
        curves_->setPen(i, pen);
        s->setName(name);
        inLegend_[std::size_t(i)] = inLegend;
        showLegend();
    }
    [[nodiscard]] QColor seriesColour(int i) const override {
        return pens_.at(std::size_t(i)).color();
    }
    // The grid's item draws the band: under the curves' item.
    void setBand(const PlotBand& band) override { grid_->setBand(band); }
    [[nodiscard]] PlotBand band() const override { return grid_->band(); }
    void setLegendVisible(bool on) override {
        legendOn_ = on;
        showLegend();
    }

    void setPoints(int i, const QList<QPointF>& points) override { curves_->setPoints(i, points); }

    void setXRange(double min, double max, bool nice) override {
        setAxis(x_, min, max, nice);
        placeCurves();
    }

    void setMarks(std::span<const PlotMark> marks) override {
        if (marks_.set(marks)) placeMarks();
    }
    [[nodiscard]] QString toolTipAt(QPoint pos) const override {
        for (const QGraphicsItem* item : view_->items(pos))
            if (!item->toolTip().isEmpty()) return item->toolTip();
        return {};
    }

    void setStyle(double textPixels, double lineWidth) override {
        QFont label = chart_->titleFont();
        label.setBold(false);
        label.setPixelSize(std::max(1, qRound(textPixels)));
        QFont title = label;
        title.setBold(true);
        title.setPixelSize(std::max(1, qRound(textPixels * 1.15)));
        chart_->setTitleFont(title);
        chart_->legend()->setFont(label);
        for (Axis* a : {x_.axis, y_.axis}) {
            a->setLabelsFont(label);
            a->setTitleFont(label);
        }
        lineWidth_ = lineWidth;
        marks_.setLineWidth(lineWidth);
        for (std::size_t i = 0; i < series_.size(); ++i) {
            QPen pen = pens_[i];
            pen.setWidthF(lineWidth);
            series_[i]->setPen(pen);
            curves_->setPen(int(i), pen);
        }
        // The x axis' last label is centred on the plot's right end: room for its half.
        const int m = qRound(textPixels / 3);
        rightMargin_ = qRound(textPixels * 1.4);
        margins_ = QMargins(m, m, rightMargin_, m);
        showLegend();
        fitLeastSize();
        fit(x_);
        fit(y_);
        placeCurves();
    }
    [[nodiscard]] QStringList tickLabels(bool x) const override {
        return (x ? x_ : y_).axis->categoriesLabels();
    }

    void setFrame(std::span<const QList<QPointF>> curves, const AxisRanges& r,
                  bool niceX) override {
        setAxis(x_, r.x0, r.x1, niceX);
        setAxis(y_, r.y0, r.y1, true);
        placeCurves();
        for (std::size_t i = 0; i < series_.size() && i < curves.size(); ++i)
            curves_->setPoints(int(i), curves[i]);
    }

    void flushChanges() override {
        // The chart's own posted events (layout), then the scene's queued dirty-item
        // pass, which is what tells the view which part of it to repaint.
        QCoreApplication::sendPostedEvents(chart_);
        if (QGraphicsScene* scene = chart_->scene())
            QCoreApplication::sendPostedEvents(scene, QEvent::MetaCall);
    }

    [[nodiscard]] AxisRanges ranges() const override {
        return {x_.axis->min(), x_.axis->max(), y_.axis->min(), y_.axis->max()};
    }
    [[nodiscard]] int plotWidth() const override {
        const int w = qRound(chart_->plotArea().width());
        return w > 0 ? w : view_->width();
    }
    [[nodiscard]] qsizetype pointCount(int i) const override { return curves_->points(i).size(); }
    [[nodiscard]] QList<QPointF> points(int i) const override { return curves_->points(i); }
    [[nodiscard]] int seriesCount() const override { return static_cast<int>(series_.size()); }
    [[nodiscard]] QString title() const override { return chart_->title(); }
    void setTitle(const QString& title) override {
        chart_->setTitle(title);
        fitLeastSize();
    }
    [[nodiscard]] QWidget* widget() override { return view_; }

  private:
    // An axis and the data it was last given: its ends and ticks follow from both
    // and from the room its labels have.
    struct AxisState {
        Axis* axis = nullptr;
        bool horizontal = false;
        bool roundEnds = false;  // free ends (a y axis, the phase plane's x)
        double lo = 0.0, hi = 1.0;
        std::vector<double> ticks;  // where the grid lines are
    };

    // The least size at which the title, the legend and both axes are drawn whole.
    void fitLeastSize() {
        const QFontMetricsF fm(chart_->legend()->font()), title(chart_->titleFont());
        const double line = fm.height();
        // Height: title, legend, the x axis' labels and title and a plot area in between.
        const int height = int(std::ceil(kLeastLines * line + kLeastExtra));
        // Width: the title; the legend (a marker and a gap beside each name); the y axis'
        // labels and title, which Qt Charts also gives at most 40 % of the width.
        double legend = line;
        for (QLegendMarker* m : chart_->legend()->markers())
            if (m->isVisible())
                legend += fm.horizontalAdvance(m->label()) + kLegendEntryLines * line;
        const double yAxis = fm.horizontalAdvance(kWidestYLabel) + line + 2 * kLabelPadding;
        const QMargins mg = chart_->margins();
        double width = std::max({title.horizontalAdvance(chart_->title()) + line, legend,
                                 yAxis / kAxisShare}) +
                       mg.left() + mg.right();
        // Many runs' names in the legend may be elided rather than widen the window.
        width = std::min(width, kMostLeastLines * line);
        view_->setMinimumSize(std::max(kLeastWidth, int(std::ceil(width))), height);
    }

    // Qt Charts' legend row, or the wrapped lines (WrappedLegend::needed says when) with
    // room for them under the axes: a name is never elided.
    void showLegend() {
        std::vector<WrappedLegend::Entry> entries;
        for (std::size_t i = 0; i < series_.size(); ++i)
            if (legendOn_ && inLegend_[i]) entries.push_back({series_[i]->name(), pens_[i]});
        const QFont font = chart_->legend()->font();
        const double width = chart_->size().width() - margins_.left() - margins_.right();
        const bool wrap = WrappedLegend::needed(entries, font, width);
        chart_->legend()->setVisible(legendOn_ && !wrap);
        for (std::size_t i = 0; i < series_.size(); ++i)
            for (QLegendMarker* m : chart_->legend()->markers(series_[i]))
                m->setVisible(inLegend_[i] && !wrap);
        const int room = legend_.showWithin(wrap ? entries : std::vector<WrappedLegend::Entry>{},
                                            font, width, chart_->size().height() / 4.0);
        // Qt Charts' margins lie outside its title and axes: the lines go in the foot.
        QMargins mg = margins_;
        mg.setBottom(mg.bottom() + room);
        if (chart_->margins() != mg) chart_->setMargins(mg);
        legend_.place(margins_.left(), margins_.bottom());
    }

    // The curves follow the plot area and the axes' ranges as shown.
    void placeCurves() {
        curves_->setFrame(chart_->plotArea(), ranges());
        grid_->setFrame(chart_->plotArea(), ranges());
        grid_->setGrid(x_.ticks, y_.ticks, x_.axis->gridLinePen());
    }

    void setAxis(AxisState& a, double min, double max, bool roundEnds) {
        if (a.lo == min && a.hi == max && a.roundEnds == roundEnds) return;
        a.lo = min, a.hi = max, a.roundEnds = roundEnds;
        fit(a);
    }

    // The finest nice ticks whose labels each fit their share of the axis; only what
    // changed is set, each change being a relayout. With rounded ends, they change
    // only when the data crosses a half step, so most frames leave the axis alone.
    void fit(AxisState& a) {
        const QRectF area = chart_->plotArea();
        double length = a.horizontal ? area.width() : area.height();
        if (!(length > 0)) length = a.horizontal ? view_->width() : view_->height();
        const QFontMetricsF fm(a.axis->labelsFont());
        const AxisTicks t = fitTicks(a.lo, a.hi, a.roundEnds, [&](const Ticks& t) {
            double need = fm.height();
            if (a.horizontal)
                for (double v : t.values)
                    need = std::max(need, fm.horizontalAdvance(tickLabel(v, t.step)));
            // Qt Charts shares the axis among the labels and one more point.
            return length / double(t.values.size() + 1) >= need + 2 * kLabelPadding + kLabelSlack;
        });
        Axis& axis = *a.axis;
        if (axis.min() != t.lo || axis.max() != t.hi) {
            axis.setRange(t.lo, t.hi);
            if (a.horizontal) placeMarks();
        }
        a.ticks = t.ticks.values;
        QStringList labels;
        for (double v : t.ticks.values) labels << tickLabel(v, t.ticks.step);
        if (a.horizontal) {
            // The x labels are centred on their ticks: the widest one's half may stand past
            // the plot's right end, so the chart keeps room for it there.
            double widest = 0.0;
            for (const QString& l : labels) widest = std::max(widest, fm.horizontalAdvance(l));
            const int right = std::max(rightMargin_, int(std::ceil(widest / 2 + kLabelSlack)));
            if (right != margins_.right()) {
                margins_.setRight(right);
                showLegend();  // sets the chart's margins
            }
        } else if (labels.size() >= 3 && atStart(y_) && atStart(x_)) {
            // Where the axes meet, the x axis' first label and the y axis' lowest would
            // touch (the y one, centred on the plot's bottom edge, reads as the x axis'):
            // the corner keeps the x one.
            labels.front().clear();
        }
        if (a.horizontal) fit(y_);  // its corner follows the x axis' first tick
        if (labels == axis.categoriesLabels()) return;
        for (const QString& l : axis.categoriesLabels()) axis.remove(l);
        if (labels.isEmpty()) return;
        // The first category starts a step before the first tick, outside the range,
        // so no grid line is drawn there; each label sits on its category's end.
        axis.setStartValue(t.ticks.values.front() - t.ticks.step);
        for (qsizetype i = 0; i < labels.size(); ++i)
            axis.append(labels[i], t.ticks.values[std::size_t(i)]);
    }

    // Whether the axis' first tick lies on its lower end.
    [[nodiscard]] static bool atStart(const AxisState& a) {
        const double span = a.axis->max() - a.axis->min();
        return !a.ticks.empty() && std::abs(a.ticks.front() - a.axis->min()) <= 1e-9 * span;
    }

    void placeMarks() { marks_.place(chart_->plotArea(), x_.axis->min(), x_.axis->max()); }

    QChart* chart_;  // owned by view_
    QChartView* view_;
    PlotCurves* grid_;            // owned by chart_
    PlotCurves* curves_;          // owned by chart_
    MarkItems marks_;             // over the plot area, children of chart_
    WrappedLegend legend_;        // in place of Qt Charts' row where that would elide
    std::vector<bool> inLegend_;  // per series, as setSeriesLook said
    bool legendOn_ = true;
    QMargins margins_;     // the chart's, without the wrapped legend's room
    int rightMargin_ = 0;  // the least right margin, from the text size
    AxisState x_, y_;
    std::vector<QLineSeries*> series_;
    std::vector<QPen> pens_;  // as added: colour and dash
    double lineWidth_ = kPenWidth;
};

}  // namespace

std::unique_ptr<Plot> makePlot(const QString& title, const QString& xLabel, const QString& yLabel,
                               QWidget* parent) {
    return std::make_unique<QtChartsPlot>(title, xLabel, yLabel, parent);
}

}  // namespace sa::ui
