#include "plot/WrappedLegend.h"

#include <QChart>
#include <QFontMetricsF>
#include <QGraphicsTextItem>
#include <QTextDocument>
#include <algorithm>
#include <cmath>

namespace sa::ui {

namespace {

// A marker and the gaps beside its name, in lines of the legend's font (as measured for
// the least width of a chart).
constexpr double kEntryLines = 1.6;

QString stroke(const QPen& pen) {
    switch (pen.style()) {
        case Qt::DashLine:
            return QStringLiteral("\u254C\u254C");  // ╌╌
        case Qt::DotLine:
            return QStringLiteral("\u2504\u2504");  // ┄┄
        default:
            return QStringLiteral("\u2501\u2501");  // ━━
    }
}

}  // namespace

WrappedLegend::WrappedLegend(QChart* chart) : chart_(chart), text_(new QGraphicsTextItem(chart)) {
    text_->setObjectName("wrappedLegend");
    text_->setZValue(6.0);  // over the chart's background, as its own legend (5)
    text_->hide();
}

double WrappedLegend::rowWidth(const std::vector<Entry>& entries, const QFont& f) {
    const QFontMetricsF fm(f);
    double w = fm.height();
    for (const Entry& e : entries) w += fm.horizontalAdvance(e.name) + kEntryLines * fm.height();
    return w;
}

int WrappedLegend::show(const std::vector<Entry>& entries, const QFont& f, double width) {
    if (entries.empty() || !(width > 0)) {
        text_->hide();
        height_ = 0;
        return 0;
    }
    QStringList parts;
    for (const Entry& e : entries) {
        // No break inside a name: its spaces and hyphens are non-breaking, the gaps
        // between the names are not.
        QString name = e.name.toHtmlEscaped();
        name.replace(' ', QChar(0x00A0)).replace('-', QChar(0x2011));
        parts << QString("<span style=\"color:%1\">%2</span>\u00A0%3")
                     .arg(e.pen.color().name(), stroke(e.pen), name);
    }
    text_->setFont(f);
    text_->document()->setDocumentMargin(0);
    text_->setTextWidth(width);
    text_->setHtml(QString("<div align=\"center\">%1</div>").arg(parts.join("&nbsp;&nbsp; ")));
    text_->show();
    // The lines and a quarter line's gap above them.
    height_ = int(std::ceil(text_->boundingRect().height() + 0.25 * QFontMetricsF(f).height()));
    return height_;
}

bool WrappedLegend::needed(const std::vector<Entry>& entries, const QFont& f, double width) {
    if (entries.empty() || !(width > 0)) return false;
    for (std::size_t i = 0; i < entries.size(); ++i)
        for (std::size_t j = i + 1; j < entries.size(); ++j)
            if (entries[i].pen.color() == entries[j].pen.color()) return true;
    return rowWidth(entries, f) > width;
}

int WrappedLegend::showWithin(const std::vector<Entry>& entries, const QFont& f, double width,
                              double most) {
    // Four runs in presentation mode's 1280 × 720 cell took four lines and cut the x axis.
    int room = show(entries, f, width);
    QFont small = f;
    for (int step = 1; room > most && step <= 4; ++step) {
        const double k = 1.0 - 0.1 * step;
        if (f.pixelSize() > 0)
            small.setPixelSize(std::max(1, qRound(f.pixelSize() * k)));
        else
            small.setPointSizeF(f.pointSizeF() * k);
        room = show(entries, small, width);
    }
    return room;
}

void WrappedLegend::place(double left, double bottom) {
    if (!text_->isVisible()) return;
    text_->setPos(left, chart_->size().height() - bottom - text_->boundingRect().height());
}

bool WrappedLegend::shown() const {
    return text_->isVisible();
}

}  // namespace sa::ui
