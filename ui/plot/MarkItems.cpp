#include "plot/MarkItems.h"

#include <QBrush>
#include <QGraphicsLineItem>
#include <QGraphicsRectItem>
#include <QPen>

namespace sa::ui {

namespace {
// Over the curves (Qt Charts draws its series at small z values).
constexpr double kMarkZ = 1000.0;

QGraphicsLineItem* lineOf(QGraphicsRectItem* item) {
    return static_cast<QGraphicsLineItem*>(item->childItems().front());
}
}  // namespace

bool MarkItems::set(std::span<const PlotMark> marks) {
    if (std::equal(marks.begin(), marks.end(), marks_.begin(), marks_.end())) return false;
    marks_.assign(marks.begin(), marks.end());
    while (items_.size() < marks_.size()) {
        auto* area = new QGraphicsRectItem(parent_);
        area->setPen(Qt::NoPen);
        area->setBrush(Qt::transparent);
        area->setZValue(kMarkZ);
        new QGraphicsLineItem(area);
        items_.push_back(area);
    }
    for (std::size_t i = 0; i < items_.size(); ++i) {
        items_[i]->setVisible(false);  // until placed
        if (i < marks_.size()) restyle(i);
    }
    return true;
}

void MarkItems::restyle(std::size_t i) {
    QPen pen(marks_[i].colour);
    pen.setStyle(Qt::DotLine);
    pen.setWidthF(lineWidth_);
    lineOf(items_[i])->setPen(pen);
    items_[i]->setToolTip(marks_[i].text);
}

void MarkItems::setLineWidth(double px) {
    lineWidth_ = px;
    for (std::size_t i = 0; i < marks_.size(); ++i) restyle(i);
}

void MarkItems::place(const QRectF& area, double x0, double x1) {
    for (std::size_t i = 0; i < items_.size(); ++i) {
        const bool inside = i < marks_.size() && x1 > x0 && marks_[i].x >= x0 && marks_[i].x <= x1;
        items_[i]->setVisible(inside && area.width() > 0);
        if (!items_[i]->isVisible()) continue;
        const double x = area.left() + (marks_[i].x - x0) / (x1 - x0) * area.width();
        items_[i]->setRect(x - kHoverHalfWidth, area.top(), 2 * kHoverHalfWidth, area.height());
        lineOf(items_[i])->setLine(x, area.top(), x, area.bottom());
    }
}

}  // namespace sa::ui
