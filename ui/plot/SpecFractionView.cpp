#include "plot/SpecFractionView.h"

#include <QPainter>

#include "plot/NiceTicks.h"
#include "plot/Palette.h"

namespace sa::ui {

namespace {
constexpr double kLeft = 150, kRight = 120, kTop = 34, kBottom = 44;
}

SpecFractionView::SpecFractionView(QWidget* parent) : QWidget(parent) {
    setMinimumSize(480, 200);
}

void SpecFractionView::setData(QString title, std::vector<SpecFraction> rows) {
    title_ = std::move(title);
    rows_ = std::move(rows);
    update();
}

void SpecFractionView::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), Qt::white);
    const QFontMetricsF fm(font());
    p.setPen(Qt::black);
    p.drawText(QRectF(0, 0, width(), kTop), Qt::AlignCenter, title_);
    const QRectF g(kLeft, kTop, std::max(10.0, width() - kLeft - kRight),
                   std::max(10.0, height() - kTop - kBottom));
    const auto px = [&](double u) { return g.left() + u * g.width(); };
    p.setPen(QPen(QColor(0xd0, 0xd0, 0xd0), 1));
    const Ticks t = niceTicks(0.0, 1.0, 6);
    for (const double v : t.values) p.drawLine(QPointF(px(v), g.top()), QPointF(px(v), g.bottom()));
    p.setPen(Qt::black);
    p.drawRect(g);
    for (const double v : t.values)
        p.drawText(QRectF(px(v) - 30, g.bottom() + 4, 60, fm.height()), Qt::AlignHCenter,
                   tickLabel(v, t.step));
    p.drawText(QRectF(g.left(), height() - fm.height() - 2, g.width(), fm.height()),
               Qt::AlignHCenter,
               QStringLiteral("fraction of runs meeting the spec (95 % interval)"));
    if (rows_.empty()) return;
    const double band = g.height() / double(rows_.size());
    for (std::size_t i = 0; i < rows_.size(); ++i) {
        const SpecFraction& r = rows_[i];
        const double y = g.top() + (double(i) + 0.5) * band;
        p.setPen(Qt::black);
        p.drawText(QRectF(0, y - fm.height() / 2, kLeft - 8, fm.height()),
                   Qt::AlignRight | Qt::AlignVCenter, r.controller);
        QString count = QStringLiteral("%1 of %2").arg(r.met).arg(r.runs);
        if (r.runs > 0) {
            const double lo = px(r.interval.lower), hi = px(r.interval.upper);
            const double h = std::min(8.0, band / 4);
            p.setPen(QPen(QColor(colour::kBlue), 2));
            p.drawLine(QPointF(lo, y), QPointF(hi, y));
            p.drawLine(QPointF(lo, y - h), QPointF(lo, y + h));
            p.drawLine(QPointF(hi, y - h), QPointF(hi, y + h));
            p.setBrush(QColor(colour::kBlue));
            p.drawEllipse(QPointF(px(r.interval.estimate), y), 4.5, 4.5);
        } else {
            count = QStringLiteral("no runs");
        }
        p.setPen(Qt::black);
        p.drawText(QRectF(g.right() + 14, y - fm.height() / 2, kRight - 14, fm.height()),
                   Qt::AlignLeft | Qt::AlignVCenter, count);
    }
}

}  // namespace sa::ui
