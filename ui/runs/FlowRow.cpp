#include "runs/FlowRow.h"

#include <algorithm>

namespace sa::ui {

FlowRow::FlowRow(int spacing) : gap_(spacing) {
    setContentsMargins(0, 0, 0, 0);
}

FlowRow::~FlowRow() {
    while (QLayoutItem* item = takeAt(0)) delete item;
}

void FlowRow::addItem(QLayoutItem* item) {
    items_.append(item);
}

QLayoutItem* FlowRow::itemAt(int i) const {
    return i >= 0 && i < items_.size() ? items_[i] : nullptr;
}

QLayoutItem* FlowRow::takeAt(int i) {
    return i >= 0 && i < items_.size() ? items_.takeAt(i) : nullptr;
}

QSize FlowRow::sizeHint() const {
    int width = 0, height = 0, shown = 0;
    for (const QLayoutItem* item : items_) {
        if (item->isEmpty()) continue;
        width += item->sizeHint().width();
        height = std::max(height, item->sizeHint().height());
        ++shown;
    }
    const QMargins m = contentsMargins();
    return {width + gap_ * std::max(0, shown - 1) + m.left() + m.right(),
            height + m.top() + m.bottom()};
}

QSize FlowRow::minimumSize() const {
    QSize widest;
    for (const QLayoutItem* item : items_)
        if (!item->isEmpty()) widest = widest.expandedTo(item->sizeHint());
    const QMargins m = contentsMargins();
    return widest + QSize(m.left() + m.right(), m.top() + m.bottom());
}

int FlowRow::heightForWidth(int width) const {
    return arrange(QRect(0, 0, width, 0), false);
}

void FlowRow::setGeometry(const QRect& r) {
    QLayout::setGeometry(r);
    arrange(r, true);
}

int FlowRow::arrange(const QRect& r, bool place) const {
    const QRect area = r.marginsRemoved(contentsMargins());
    int x = area.x(), y = area.y(), rowHeight = 0;
    for (QLayoutItem* item : items_) {
        if (item->isEmpty()) continue;
        const QSize size = item->sizeHint();
        // A new row when this item would pass the right edge (never for a row's first).
        if (x > area.x() && x + size.width() > area.right() + 1) {
            x = area.x();
            y += rowHeight + gap_;
            rowHeight = 0;
        }
        if (place) item->setGeometry(QRect(QPoint(x, y), size));
        x += size.width() + gap_;
        rowHeight = std::max(rowHeight, size.height());
    }
    const QMargins m = contentsMargins();
    return y + rowHeight - r.y() + m.bottom();
}

}  // namespace sa::ui
