#include "plot/PlotCurves.h"

#include <QPaintDevice>
#include <QPainter>
#include <algorithm>

namespace sa::ui {

PlotCurves::PlotCurves(QGraphicsItem* parent) : QGraphicsItem(parent) {
    setFlag(QGraphicsItem::ItemClipsToShape, false);
}

int PlotCurves::add(const QPen& pen) {
    curves_.push_back({pen, {}, {}, true});
    return int(curves_.size()) - 1;
}

void PlotCurves::setPen(int curve, const QPen& pen) {
    Curve& c = curves_.at(std::size_t(curve));
    if (c.pen == pen) return;
    c.pen = pen;
    if (!c.points.isEmpty()) update();
}

void PlotCurves::setPoints(int curve, const QList<QPointF>& points) {
    Curve& c = curves_.at(std::size_t(curve));
    if (c.points.isEmpty() && points.isEmpty()) return;
    c.points = points;
    c.stale = true;
    update();
}

const QList<QPointF>& PlotCurves::points(int curve) const {
    return curves_.at(std::size_t(curve)).points;
}

void PlotCurves::setFrame(const QRectF& area, const AxisRanges& ranges) {
    const bool moved = area != area_ || ranges.x0 != ranges_.x0 || ranges.x1 != ranges_.x1 ||
                       ranges.y0 != ranges_.y0 || ranges.y1 != ranges_.y1;
    if (!moved) return;
    if (area != area_) prepareGeometryChange();
    area_ = area;
    ranges_ = ranges;
    for (Curve& c : curves_) c.stale = true;
    update();
}

void PlotCurves::setGrid(const std::vector<double>& xs, const std::vector<double>& ys,
                         const QPen& pen) {
    if (xs == gridX_ && ys == gridY_ && pen == gridPen_) return;
    gridX_ = xs;
    gridY_ = ys;
    gridPen_ = pen;
    update();
}

void PlotCurves::setBand(const PlotBand& band) {
    if (band == band_) return;
    band_ = band;
    update();
}

void PlotCurves::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
    const double dx = ranges_.x1 - ranges_.x0, dy = ranges_.y1 - ranges_.y0;
    if (!(dx > 0) || !(dy > 0) || area_.isEmpty()) return;
    const double sx = area_.width() / dx, sy = area_.height() / dy;
    // A figure is drawn through a scaling device transform (the window rendered onto the
    // figure's pixels); a screen of several pixels a point has a device pixel ratio.
    const bool scaled =
        painter->device()->devicePixelRatio() > 1.0 || painter->deviceTransform().isScaling();
    painter->save();
    painter->setClipRect(area_);
    painter->setBrush(Qt::NoBrush);
    if (!gridX_.empty() || !gridY_.empty()) {
        QPen grid = gridPen_;
        grid.setCosmetic(true);
        painter->setPen(grid);
        for (double x : gridX_)
            if (x >= ranges_.x0 && x <= ranges_.x1) {
                const double px = area_.left() + (x - ranges_.x0) * sx;
                painter->drawLine(QPointF(px, area_.top()), QPointF(px, area_.bottom()));
            }
        for (double y : gridY_)
            if (y >= ranges_.y0 && y <= ranges_.y1) {
                const double py = area_.bottom() - (y - ranges_.y0) * sy;
                painter->drawLine(QPointF(area_.left(), py), QPointF(area_.right(), py));
            }
    }
    if (band_.fill.isValid()) {
        const double a = area_.bottom() - (band_.y0 - ranges_.y0) * sy;
        const double b = area_.bottom() - (band_.y1 - ranges_.y0) * sy;
        painter->fillRect(
            QRectF(QPointF(area_.left(), std::min(a, b)), QPointF(area_.right(), std::max(a, b))),
            band_.fill);
    }
    for (Curve& c : curves_) {
        if (c.points.size() < 2) continue;  // a line needs two points, as a chart series
        if (c.stale) {
            c.mapped.resize(c.points.size());
            for (qsizetype i = 0; i < c.points.size(); ++i)
                c.mapped[i] = {area_.left() + (c.points[i].x() - ranges_.x0) * sx,
                               area_.bottom() - (c.points[i].y() - ranges_.y0) * sy};
            c.stale = false;
        }
        QPen pen = c.pen;
        // Cosmetic (one device pixel per pen pixel, the fast path) on a screen; a figure
        // drawn at several pixels a layout pixel scales its pen with them, or its curves
        // would be hairlines at print resolution.
        pen.setCosmetic(!scaled);
        painter->setPen(pen);
        painter->drawPolyline(c.mapped);
    }
    painter->restore();
}

}  // namespace sa::ui
