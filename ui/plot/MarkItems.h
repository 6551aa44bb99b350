#pragma once
/// @file MarkItems.h
/// A chart's marks as graphics items over its plot area: a dotted line each, and a
/// few pixels either side of it that show the mark's text as a tooltip.

#include <QRectF>
#include <span>
#include <vector>

#include "plot/Plot.h"

class QGraphicsItem;
class QGraphicsRectItem;

namespace sa::ui {

class MarkItems {
  public:
    /// Half the width of a mark's hover area, px.
    static constexpr double kHoverHalfWidth = 4.0;

    /// The items are children of parent (the chart), drawn over its curves.
    explicit MarkItems(QGraphicsItem* parent) : parent_(parent) {}

    /// New marks; false when they equal the current ones (nothing to do).
    bool set(std::span<const PlotMark> marks);
    /// Puts every mark at its x over area, which spans x0..x1; hides those outside.
    void place(const QRectF& area, double x0, double x1);
    /// Line width of the marks, px (presentation mode draws them thicker).
    void setLineWidth(double px);

  private:
    void restyle(std::size_t i);

    QGraphicsItem* parent_;
    std::vector<PlotMark> marks_;
    std::vector<QGraphicsRectItem*> items_;  // one hover area each, its line a child
    double lineWidth_ = 1.0;
};

}  // namespace sa::ui
