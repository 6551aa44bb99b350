#pragma once
// The tick labels a chart shows, read from its scene as a reader sees them (the
// visible text items beside the plot area, legend and titles left out), and the
// checks every axis passes: no label elided, numbers 1, 2 or 5 × 10ⁿ apart, zero
// printed "0".
#include <QChart>
#include <QChartView>
#include <QGraphicsScene>
#include <QGraphicsTextItem>
#include <QLegend>
#include <QLegendMarker>
#include <QStringList>
#include <QTextDocument>
#include <QWidget>
#include <algorithm>
#include <cmath>

namespace sa::test {

struct AxisLabels {
    QStringList x, y;      // left to right, bottom to top
    double pixelSize = 0;  // the largest label's font, px
    // Where each label's text is drawn, in the view's pixels (its document's margin off).
    std::vector<QRectF> xBoxes, yBoxes;
};

inline AxisLabels axisLabels(QWidget* chartWidget) {
    AxisLabels out;
    auto* view = qobject_cast<QChartView*>(chartWidget);
    if (!view || !view->chart()) return out;
    QChart* chart = view->chart();
    const QRectF plot = chart->plotArea();
    struct Label {
        double pos;
        QString text;
        QRectF ink;
    };
    std::vector<Label> xs, ys;
    for (QGraphicsItem* item : chart->scene()->items()) {
        auto* text = dynamic_cast<QGraphicsTextItem*>(item);
        if (!text || !text->isVisible() || text->toPlainText().isEmpty()) continue;
        bool inLegend = false;
        for (QGraphicsItem* p = item->parentItem(); p; p = p->parentItem())
            inLegend = inLegend || p == chart->legend();
        if (inLegend) continue;
        const QString s = text->toPlainText();
        if (s == chart->title()) continue;
        const QRectF box = text->sceneBoundingRect();
        const QPointF c = box.center();
        const double m = text->document()->documentMargin();
        const QRectF ink = view->mapFromScene(box.adjusted(m, m, -m, -m)).boundingRect();
        // Axis titles are words; tick labels are numbers (or what elision left of them).
        if (s.contains('[') || s == "S") continue;
        // An x label lies wholly below the plot; the y axis' lowest label is centred on
        // the plot's bottom edge, and beside it.
        if (box.top() > plot.bottom() - 2 && c.x() >= plot.left() - 40 &&
            c.x() <= plot.right() + 40)
            xs.push_back({c.x(), s, ink});
        else if (box.right() < plot.left() + 2 && c.y() >= plot.top() - 20 &&
                 c.y() <= plot.bottom() + 20)
            ys.push_back({-c.y(), s, ink});
        else
            continue;
        const QFontInfo info(text->font());
        out.pixelSize = std::max(out.pixelSize, double(info.pixelSize()));
    }
    const auto along = [](const Label& a, const Label& b) { return a.pos < b.pos; };
    std::sort(xs.begin(), xs.end(), along);
    std::sort(ys.begin(), ys.end(), along);
    for (const Label& l : xs) out.x << l.text, out.xBoxes.push_back(l.ink);
    for (const Label& l : ys) out.y << l.text, out.yBoxes.push_back(l.ink);
    return out;
}

// "" when the labels of one axis read as nice ticks; what is wrong otherwise.
inline QString checkTicks(const QStringList& labels) {
    if (labels.size() < 2)
        return QString("only %1 label(s): %2").arg(labels.size()).arg(labels.join(" "));
    std::vector<double> v;
    for (QString s : labels) {
        if (s.contains(QChar(0x2026)) || s.contains("..")) return "elided label: " + s;
        s.replace(QChar(0x2212), '-');
        bool ok = false;
        const double d = s.toDouble(&ok);
        if (!ok) return "not a number: " + s;
        v.push_back(d);
    }
    const double step = v[1] - v[0];
    if (!(step > 0)) return "not increasing: " + labels.join(" ");
    for (std::size_t i = 1; i < v.size(); ++i)
        if (std::abs(v[i] - v[i - 1] - step) > 1e-6 * step)
            return "unevenly spaced: " + labels.join(" ");
    const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
    bool nice = false;
    for (double m : {1.0, 2.0, 5.0}) nice = nice || std::abs(mantissa - m) < 1e-6;
    if (!nice) return QString("step %1 is not 1, 2 or 5 × 10ⁿ: ").arg(step) + labels.join(" ");
    for (std::size_t i = 0; i < v.size(); ++i) {
        if (std::abs(v[i]) < 1e-6 * step && labels[int(i)] != "0")
            return "zero printed as " + labels[int(i)];
        if (std::abs(v[i] / step - std::round(v[i] / step)) > 1e-6)
            return "not a multiple of the step: " + labels[int(i)];
    }
    return {};
}

// The chart's plot area, in its view's pixels.
inline QRectF plotArea(QWidget* chartWidget) {
    auto* view = qobject_cast<QChartView*>(chartWidget);
    return view && view->chart() ? view->chart()->plotArea() : QRectF();
}

// What of a chart a reader cannot read: its title, its legend's names or its axes'
// titles drawn other than set (Qt Charts elides them where they do not fit), hidden,
// or outside the view; "" when all are whole. The axes' titles are those given.
inline QString wholeText(QWidget* chartWidget, const QStringList& axisTitles) {
    auto* view = qobject_cast<QChartView*>(chartWidget);
    if (!view || !view->chart()) return "not a chart";
    QChart* chart = view->chart();
    QStringList want = axisTitles;
    want << chart->title();
    for (QLegendMarker* m : chart->legend()->markers())
        if (m->isVisible()) want << m->label();
    QStringList wrong;
    const QRectF inside = QRectF(view->rect());
    for (const QString& text : want) {
        bool whole = false;
        for (QGraphicsItem* item : chart->scene()->items()) {
            auto* t = dynamic_cast<QGraphicsTextItem*>(item);
            if (!t || !t->isVisible() || t->toPlainText() != text) continue;
            const QRectF r = view->mapFromScene(t->sceneBoundingRect()).boundingRect();
            whole = whole || inside.contains(r.adjusted(2, 2, -2, -2));
        }
        if (!whole) wrong << "'" + text + "'";
    }
    return wrong.isEmpty() ? QString() : "not whole: " + wrong.join(", ");
}

}  // namespace sa::test
