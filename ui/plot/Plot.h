#pragma once
/// @file Plot.h
/// The project's own small chart interface. Qt Charts is deprecated from Qt 6.10
/// in favour of Qt Graphs (docs/model.md §5): only QtChartsPlot.cpp knows which one draws.

#include <QColor>
#include <QList>
#include <QPoint>
#include <QPointF>
#include <QString>
#include <QStringList>
#include <memory>
#include <span>

class QWidget;

namespace sa::ui {

/// The ranges of a chart's axes.
struct AxisRanges {
    double x0 = 0.0, x1 = 1.0, y0 = 0.0, y1 = 1.0;
};

/// A vertical line at x (a moment on a time axis) with its text on hover.
struct PlotMark {
    double x = 0.0;
    QColor colour;
    QString text;
    bool operator==(const PlotMark&) const = default;
};

/// A band across a chart's plot area, between y0 and y1, filled in its colour (with its
/// alpha) over the grid and under the curves; none for an invalid colour.
struct PlotBand {
    double y0 = 0.0, y1 = 0.0;
    QColor fill;
    bool operator==(const PlotBand&) const = default;
};

/// A chart of a few named curves with linear axes. Drawn by raster painting,
/// never OpenGL, so offscreen runs and exports work.
class Plot {
  public:
    virtual ~Plot() = default;
    /// Adds a curve; returns its index.
    virtual int addSeries(const QString& name, const QColor& color, bool dashed = false) = 0;
    /// Restyles a curve: its name, colour and dash (Qt::SolidLine, DashLine, DotLine), and
    /// whether the legend lists it.
    virtual void setSeriesLook(int series, const QString& name, const QColor& color,
                               Qt::PenStyle style, bool inLegend) = 0;
    virtual void setLegendVisible(bool on) = 0;
    /// The curve's colour as last styled.
    [[nodiscard]] virtual QColor seriesColour(int series) const = 0;
    virtual void setBand(const PlotBand& band) = 0;
    [[nodiscard]] virtual PlotBand band() const = 0;
    /// Replaces the whole curve at once (one replace() per frame).
    virtual void setPoints(int series, const QList<QPointF>& points) = 0;
    /// nice: round the ends to tick-friendly numbers (not for a scrolling time axis,
    /// whose ticks stay at round times while the range slides).
    virtual void setXRange(double min, double max, bool nice = false) = 0;
    /// One frame: both ranges, then every curve (curves[i] for series i), so each
    /// curve's geometry is computed once per frame rather than once per change.
    virtual void setFrame(std::span<const QList<QPointF>> curves, const AxisRanges& r,
                          bool niceX = false) = 0;
    /// Replaces the chart's marks: a dotted line each, across the plot area, wherever x is
    /// within the x range; hovering one shows its text.
    virtual void setMarks(std::span<const PlotMark> marks) = 0;
    /// The text a tooltip shows at this point of widget() (a mark's), or empty.
    [[nodiscard]] virtual QString toolTipAt(QPoint pos) const = 0;
    /// Text of titles, legend and tick labels, px, and the curves' pen width, px
    /// (wider than 1 px costs frame time: presentation mode).
    virtual void setStyle(double textPixels, double lineWidth) = 0;
    /// The tick labels of the x (or y) axis, in increasing order.
    [[nodiscard]] virtual QStringList tickLabels(bool x) const = 0;
    /// The axes' ranges as shown (after rounding).
    [[nodiscard]] virtual AxisRanges ranges() const = 0;
    /// Hands the chart's queued changes (layout, scene updates) to its widget now,
    /// so that a synchronous paint right after draws them.
    virtual void flushChanges() = 0;
    /// Width of the area the curves are drawn in, px (the widget's before the first layout).
    [[nodiscard]] virtual int plotWidth() const = 0;
    [[nodiscard]] virtual qsizetype pointCount(int series) const = 0;
    /// The curve as last set (tests compare what a frame plotted).
    [[nodiscard]] virtual QList<QPointF> points(int series) const = 0;
    [[nodiscard]] virtual int seriesCount() const = 0;
    [[nodiscard]] virtual QString title() const = 0;
    virtual void setTitle(const QString& title) = 0;
    /// The widget that shows the chart; owned by the Plot's parent.
    [[nodiscard]] virtual QWidget* widget() = 0;
};

/// A Plot drawn with Qt Charts, as a child of parent.
std::unique_ptr<Plot> makePlot(const QString& title, const QString& xLabel, const QString& yLabel,
                               QWidget* parent);

}  // namespace sa::ui
