#pragma once
/// @file Plot.h
/// The project's own small chart interface. Qt Charts is deprecated from Qt 6.10
/// in favour of Qt Graphs (NOTES §5): only QtChartsPlot.cpp knows which one draws.

#include <QColor>
#include <QList>
#include <QPointF>
#include <QString>
#include <memory>

class QWidget;

namespace sa::ui {

/// A chart of a few named curves with linear axes. Drawn by raster painting,
/// never OpenGL, so offscreen runs and exports work.
class Plot {
  public:
    virtual ~Plot() = default;
    /// Adds a curve; returns its index.
    virtual int addSeries(const QString& name, const QColor& color, bool dashed = false) = 0;
    /// Replaces the whole curve at once (one replace() per frame).
    virtual void setPoints(int series, const QList<QPointF>& points) = 0;
    /// nice: round the ends to tick-friendly numbers (not for a scrolling time axis).
    virtual void setXRange(double min, double max, bool nice = false) = 0;
    virtual void setYRange(double min, double max) = 0;
    [[nodiscard]] virtual qsizetype pointCount(int series) const = 0;
    /// The curve as last set (tests compare what a frame plotted).
    [[nodiscard]] virtual QList<QPointF> points(int series) const = 0;
    [[nodiscard]] virtual int seriesCount() const = 0;
    [[nodiscard]] virtual QString title() const = 0;
    /// The widget that shows the chart; owned by the Plot's parent.
    [[nodiscard]] virtual QWidget* widget() = 0;
};

/// A Plot drawn with Qt Charts, as a child of parent.
std::unique_ptr<Plot> makePlot(const QString& title, const QString& xLabel, const QString& yLabel,
                               QWidget* parent);

}  // namespace sa::ui
