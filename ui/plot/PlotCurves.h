#pragma once
/// @file PlotCurves.h
/// A chart's curves, drawn as one item over its plot area.

#include <QGraphicsItem>
#include <QList>
#include <QPen>
#include <QPointF>
#include <QPolygonF>
#include <vector>

#include "plot/Plot.h"

namespace sa::ui {

/// Draws every curve of a chart as one polyline each, in data coordinates mapped
/// linearly onto the plot area and clipped to it. A chart library's own series item
/// recomputes a stroked outline of its curve for hit testing at every change and draws
/// it segment by segment; a live frame needs neither: here a change only marks the
/// curve, and a paint maps each marked one once and draws it in one call with a
/// cosmetic pen (the raster engine's fast line drawer, dashes included). Its grid
/// lines likewise replace the chart's own line items, each of which outlined itself
/// with a path stroker whenever the axis moved.
class PlotCurves : public QGraphicsItem {
  public:
    explicit PlotCurves(QGraphicsItem* parent = nullptr);

    /// Adds a curve drawn with pen; returns its index.
    int add(const QPen& pen);
    void setPen(int curve, const QPen& pen);
    void setPoints(int curve, const QList<QPointF>& points);
    [[nodiscard]] const QList<QPointF>& points(int curve) const;
    [[nodiscard]] int count() const { return int(curves_.size()); }
    /// Where the curves are drawn (the parent's coordinates), and the data ranges its
    /// edges stand for.
    void setFrame(const QRectF& area, const AxisRanges& ranges);
    /// Grid lines at these x and y values (those within the ranges), under the curves.
    void setGrid(const std::vector<double>& xs, const std::vector<double>& ys, const QPen& pen);

    /// A band filled across the area, over the grid and under the curves.
    void setBand(const PlotBand& band);
    [[nodiscard]] const PlotBand& band() const { return band_; }

    [[nodiscard]] QRectF boundingRect() const override { return area_; }
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

  private:
    struct Curve {
        QPen pen;
        QList<QPointF> points;
        QPolygonF mapped;   // in item coordinates, for the frame below
        bool stale = true;  // points or frame changed since it was mapped
    };

    std::vector<Curve> curves_;
    std::vector<double> gridX_, gridY_;
    QPen gridPen_;
    QRectF area_;
    AxisRanges ranges_;
    PlotBand band_;
};

}  // namespace sa::ui
