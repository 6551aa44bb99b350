#include "plot/HeatMapView.h"

#include <QHelpEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QToolTip>

#include <algorithm>
#include <array>
#include <cmath>

#include "plot/NiceTicks.h"

namespace sa::ui {

namespace {

constexpr double kLeft = 64, kRight = 112, kTop = 28, kBottom = 46;
constexpr double kBarWidth = 14;
const QColor kDiverged(0x30, 0x30, 0x30);
const QColor kRefused(0xc8, 0xc8, 0xc8);

// Where a grid value sits on its axis: cells are centred on their values and meet
// half-way between neighbours, so the axis runs from half a cell before the first.
struct AxisMap {
    double lo, hi;  // the outer edges of the first and last cells
    static AxisMap of(const std::vector<double>& v) {
        if (v.size() < 2) return {v.empty() ? 0.0 : v[0] - 0.5, v.empty() ? 1.0 : v[0] + 0.5};
        const double h0 = (v[1] - v[0]) / 2, h1 = (v.back() - v[v.size() - 2]) / 2;
        return {v.front() - h0, v.back() + h1};
    }
    [[nodiscard]] double unit(double x) const { return (x - lo) / (hi - lo); }
};

// The edges of cell i along an axis, in axis units.
std::pair<double, double> cellEdges(const std::vector<double>& v, std::size_t i) {
    const AxisMap m = AxisMap::of(v);
    const double a = i == 0 ? m.lo : (v[i - 1] + v[i]) / 2;
    const double b = i + 1 == v.size() ? m.hi : (v[i] + v[i + 1]) / 2;
    return {a, b};
}

QString shortNumber(double v) {
    return QString::number(v, 'g', 4);
}

}  // namespace

QColor rampColour(double u) {
    // Anchors of the viridis colour map (van der Walt and Smith, 2015) at 0, ¼, ½, ¾, 1.
    static constexpr std::array<std::array<int, 3>, 5> kAnchors{{{0x44, 0x01, 0x54},
                                                                 {0x3b, 0x52, 0x8b},
                                                                 {0x21, 0x91, 0x8c},
                                                                 {0x5e, 0xc9, 0x62},
                                                                 {0xfd, 0xe7, 0x25}}};
    u = std::clamp(u, 0.0, 1.0) * 4.0;
    const auto i = std::min<std::size_t>(3, static_cast<std::size_t>(u));
    const double f = u - double(i);
    const auto mix = [&](int c) {
        return int(std::lround(kAnchors[i][c] + f * (kAnchors[i + 1][c] - kAnchors[i][c])));
    };
    return QColor(mix(0), mix(1), mix(2));
}

ColourScale ColourScale::over(const std::vector<const HeatMapData*>& maps) {
    double lo = INFINITY, hi = -INFINITY;
    for (const HeatMapData* m : maps)
        for (std::size_t i = 0; i < m->value.size(); ++i)
            if (m->kind[i] == CellKind::Value && std::isfinite(m->value[i])) {
                lo = std::min(lo, m->value[i]);
                hi = std::max(hi, m->value[i]);
            }
    if (!(lo <= hi)) return {};
    ColourScale s{lo, hi, lo > 0 && hi / lo > 100};
    if (s.hi == s.lo) s.hi = s.lo + (s.lo == 0 ? 1.0 : std::abs(s.lo) * 1e-6);
    return s;
}

double ColourScale::position(double v) const {
    const double u = log ? std::log(v / lo) / std::log(hi / lo) : (v - lo) / (hi - lo);
    return std::clamp(std::isfinite(u) ? u : (v > lo ? 1.0 : 0.0), 0.0, 1.0);
}

HeatMapView::HeatMapView(QWidget* parent) : QWidget(parent) {
    setMinimumSize(320, 240);
    setMouseTracking(true);
}

void HeatMapView::setData(HeatMapData data, ColourScale scale) {
    data_ = std::move(data);
    scale_ = scale;
    update();
}

QRectF HeatMapView::gridRect() const {
    return QRectF(kLeft, kTop, std::max(10.0, width() - kLeft - kRight),
                  std::max(10.0, height() - kTop - kBottom));
}

std::optional<std::size_t> HeatMapView::cellAt(QPoint p) const {
    const QRectF g = gridRect();
    if (data_.x.empty() || data_.y.empty() || !g.contains(p)) return std::nullopt;
    const AxisMap mx = AxisMap::of(data_.x), my = AxisMap::of(data_.y);
    const double x = mx.lo + (p.x() - g.left()) / g.width() * (mx.hi - mx.lo);
    const double y = my.lo + (g.bottom() - p.y()) / g.height() * (my.hi - my.lo);
    const auto nearest = [](const std::vector<double>& v, double t) {
        return static_cast<std::size_t>(std::min_element(v.begin(), v.end(),
                                                         [t](double a, double b) {
                                                             return std::abs(a - t) <
                                                                    std::abs(b - t);
                                                         }) -
                                        v.begin());
    };
    return data_.index(nearest(data_.x, x), nearest(data_.y, y));
}

QString HeatMapView::cellText(std::size_t cell) const {
    const std::size_t ix = cell % data_.x.size(), iy = cell / data_.x.size();
    QString what;
    switch (data_.kind[cell]) {
        case CellKind::Value:
            what = data_.valueLabel + " = " + shortNumber(data_.value[cell]);
            if (!data_.valueUnit.isEmpty()) what += ' ' + data_.valueUnit;
            break;
        case CellKind::Diverged:
            what = QStringLiteral("diverged");
            break;
        case CellKind::Refused:
            what = QStringLiteral("refused (a cross-field rule)");
            break;
        case CellKind::Missing:
            what = QStringLiteral("no value (not run, or the figure does not exist)");
            break;
    }
    return QStringLiteral("%1 = %2\n%3 = %4\n%5")
        .arg(data_.xLabel, shortNumber(data_.x[ix]), data_.yLabel, shortNumber(data_.y[iy]), what);
}

bool HeatMapView::event(QEvent* e) {
    if (e->type() == QEvent::ToolTip) {
        const auto* help = static_cast<QHelpEvent*>(e);
        if (const auto cell = cellAt(help->pos()))
            QToolTip::showText(help->globalPos(), cellText(*cell), this);
        else
            QToolTip::hideText();
        return true;
    }
    return QWidget::event(e);
}

void HeatMapView::mousePressEvent(QMouseEvent* e) {
    if (const auto cell = cellAt(e->position().toPoint()); cell && onClick) onClick(*cell);
    QWidget::mousePressEvent(e);
}

// Axes: a tick at each cell's centre, named by its value (the values the grid ran);
// every k-th when every one's label would not fit, the first always.
std::vector<HeatMapView::AxisTick> HeatMapView::ticks(bool x) const {
    const std::vector<double>& values = x ? data_.x : data_.y;
    if (values.empty()) return {};
    const QRectF g = gridRect();
    const QFontMetricsF fm(font());
    const AxisMap m = AxisMap::of(values);
    const double length = x ? g.width() : g.height();
    double need = fm.height() + 4;
    if (x)
        for (const double v : values)
            need = std::max(need, fm.horizontalAdvance(shortNumber(v)) + 8);
    const double cell = length / double(values.size());
    const auto every = std::max<std::size_t>(1, std::size_t(std::ceil(need / cell)));
    std::vector<AxisTick> out;
    for (std::size_t i = 0; i < values.size(); i += every) {
        const double u = m.unit(values[i]);
        out.push_back({values[i], shortNumber(values[i]),
                       x ? g.left() + u * g.width() : g.bottom() - u * g.height()});
    }
    return out;
}

void HeatMapView::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.fillRect(rect(), Qt::white);
    const QRectF g = gridRect();
    const QFontMetricsF fm(font());
    p.setPen(Qt::black);
    p.drawText(QRectF(0, 0, width(), kTop), Qt::AlignCenter, data_.title);
    if (data_.x.empty() || data_.y.empty()) return;
    const AxisMap mx = AxisMap::of(data_.x), my = AxisMap::of(data_.y);
    const auto px = [&](double x) { return g.left() + mx.unit(x) * g.width(); };
    const auto py = [&](double y) { return g.bottom() - my.unit(y) * g.height(); };
    bool anyDiverged = false, anyRefused = false;
    for (std::size_t iy = 0; iy < data_.y.size(); ++iy)
        for (std::size_t ix = 0; ix < data_.x.size(); ++ix) {
            const auto [x0, x1] = cellEdges(data_.x, ix);
            const auto [y0, y1] = cellEdges(data_.y, iy);
            const QRectF r(QPointF(px(x0), py(y1)), QPointF(px(x1), py(y0)));
            const std::size_t c = data_.index(ix, iy);
            switch (data_.kind[c]) {
                case CellKind::Value:
                    p.fillRect(r, rampColour(scale_.position(data_.value[c])));
                    break;
                case CellKind::Diverged:
                    p.fillRect(r, kDiverged);
                    p.fillRect(r, QBrush(Qt::white, Qt::BDiagPattern));
                    anyDiverged = true;
                    break;
                case CellKind::Refused:
                    p.fillRect(r, kRefused);
                    p.fillRect(r, QBrush(Qt::black, Qt::DiagCrossPattern));
                    anyRefused = true;
                    break;
                case CellKind::Missing:
                    break;
            }
        }
    p.setPen(QPen(Qt::black, 1));
    p.drawRect(g);
    for (const AxisTick& t : ticks(true)) {
        p.drawLine(QPointF(t.px, g.bottom()), QPointF(t.px, g.bottom() + 4));
        p.drawText(QRectF(t.px - 40, g.bottom() + 5, 80, fm.height()), Qt::AlignHCenter, t.label);
    }
    for (const AxisTick& t : ticks(false)) {
        p.drawLine(QPointF(g.left() - 4, t.px), QPointF(g.left(), t.px));
        p.drawText(QRectF(0, t.px - fm.height() / 2, g.left() - 6, fm.height()),
                   Qt::AlignRight | Qt::AlignVCenter, t.label);
    }
    p.drawText(QRectF(g.left(), height() - fm.height() - 2, g.width(), fm.height()),
               Qt::AlignHCenter, data_.xLabel);
    p.save();
    p.translate(fm.height() / 2 + 2, g.center().y());
    p.rotate(-90);
    p.drawText(QRectF(-g.height() / 2, -fm.height() / 2, g.height(), fm.height()), Qt::AlignCenter,
               data_.yLabel);
    p.restore();
    // The colour bar, its ticks and the legend of the cells that carry no value.
    const QRectF bar(g.right() + 12, g.top(), kBarWidth, g.height() * 0.7);
    for (int i = 0; i < int(bar.height()); ++i)
        p.fillRect(QRectF(bar.left(), bar.bottom() - i - 1, bar.width(), 1),
                   rampColour((i + 0.5) / bar.height()));
    p.drawRect(bar);
    std::vector<std::pair<double, QString>> marks;
    if (scale_.log) {
        for (double e = std::ceil(std::log10(scale_.lo)); e <= std::log10(scale_.hi) + 1e-9; ++e)
            marks.emplace_back(std::pow(10.0, e), QStringLiteral("1e%1").arg(int(e)));
    } else {
        const Ticks t = niceTicks(scale_.lo, scale_.hi, 5);
        for (const double v : t.values) marks.emplace_back(v, tickLabel(v, t.step));
    }
    for (const auto& [v, label] : marks) {
        const double y = bar.bottom() - scale_.position(v) * bar.height();
        p.drawLine(QPointF(bar.right(), y), QPointF(bar.right() + 3, y));
        p.drawText(QRectF(bar.right() + 5, y - fm.height() / 2, kRight, fm.height()),
                   Qt::AlignLeft | Qt::AlignVCenter, label);
    }
    double ly = bar.bottom() + 10;
    const auto legend = [&](const QColor& fill, Qt::BrushStyle hatch, const QColor& ink,
                            const QString& text) {
        const QRectF sw(bar.left(), ly, kBarWidth, kBarWidth);
        p.fillRect(sw, fill);
        p.fillRect(sw, QBrush(ink, hatch));
        p.drawRect(sw);
        p.drawText(QRectF(sw.right() + 4, ly - 2, kRight, kBarWidth + 4), Qt::AlignVCenter, text);
        ly += kBarWidth + 6;
    };
    if (anyDiverged) legend(kDiverged, Qt::BDiagPattern, Qt::white, QStringLiteral("diverged"));
    if (anyRefused) legend(kRefused, Qt::DiagCrossPattern, Qt::black, QStringLiteral("refused"));
}

}  // namespace sa::ui
