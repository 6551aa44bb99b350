#include "views/FuzzyView.h"

#include <QEvent>
#include <QFontMetricsF>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

namespace sa::ui {

namespace {
const QColor kUpper(0x1f, 0x77, 0xb4);
const QColor kFootprint(0x1f, 0x77, 0xb4, 50);
const QColor kInput(0xd6, 0x27, 0x28);
constexpr int kCurveSamples = 200;
constexpr double kMargin = 6.0, kTick = 3.0;

// Where u (rad) and a membership grade mu fall in the rectangle of an input.
QPointF toPixel(const QRectF& r, double domain, double u, double mu) {
    const double d = domain * 1.15;
    return {r.left() + (u + d) / (2 * d) * r.width(), r.bottom() - mu * r.height()};
}

// n in subscript digits: A₁₂.
QString subscript(int n) {
    QString out;
    for (const QChar c : QString::number(n)) out += QChar(0x2080 + (c.unicode() - '0'));
    return out;
}

QString number(double v) {
    return QString::number(v, 'g', 3).replace('-', QChar(0x2212));
}
}  // namespace

FuzzyView::FuzzyView(QWidget* parent) : QWidget(parent) {
    setMinimumSize(260, 240);
    setModel({}, {});
}

FuzzyView::~FuzzyView() = default;

void FuzzyView::setModel(const ArmParams& nominal, const FuzzyModelParams& params) {
    if (model_ && nominal == nominal_ && params == params_) return;
    nominal_ = nominal;
    params_ = params;
    model_ = std::make_unique<FuzzyNominalModel>(nominal, params);
    error_ = approximationError(*model_, nominal, params.domain, 41);
    sets_ = QPixmap();
    setInputs(q1_, q2_);
}

void FuzzyView::setInputs(double q1, double q2) {
    q1_ = q1;
    q2_ = q2;
    model_->firings(Vec2(q1, q2), firings_);
    update();
}

QString FuzzyView::errorText() const {
    const Vec2 q(q1_, q2_);
    const ExactNominalModel exact(nominal_);
    const double dM = (model_->inertia(q) - exact.inertia(q)).cwiseAbs().maxCoeff();
    const double dG = (model_->gravity(q) - exact.gravity(q)).cwiseAbs().maxCoeff();
    return tr("Here: |M̂−M₀| = %1 kg·m², |Ĝ−G₀| = %2 N·m. Over the domain: max %3 kg·m² / "
              "%4 N·m, RMS %5 kg·m² / %6 N·m")
        .arg(number(dM), number(dG), number(error_.maxInertia), number(error_.maxGravity),
             number(error_.rmsInertia), number(error_.rmsGravity));
}

// Top to bottom: each plot under its title line and over its ticks' line, then the
// model's error, wrapped; on the left the y axis' name and ticks. All from the font, so
// that a larger text (presentation mode) shrinks the plots rather than cut the text.
FuzzyView::Layout FuzzyView::layout() const {
    const QFontMetricsF fm(font());
    Layout l;
    l.line = fm.height();
    const double left = kMargin + fm.horizontalAdvance(QStringLiteral("μ 1")) + kTick + 2;
    const double right = kMargin + fm.horizontalAdvance(QStringLiteral("−1.57")) / 2;
    const double w = std::max(10.0, width() - left - right);
    const double text =
        fm.boundingRect(QRectF(0, 0, width() - 2 * kMargin, 1e4), Qt::TextWordWrap, errorText())
            .height();
    const double h =
        std::max(10.0, (height() - 2 * kMargin - text - 3 * (2.5 * l.line + kMargin)) / 3.0);
    double y = kMargin;
    QRectF* plots[] = {&l.in1, &l.in2, &l.firings};
    for (QRectF* r : plots) {
        *r = QRectF(left, y + 1.5 * l.line, w, h);  // the title, half a line to the "1"
        y = r->bottom() + l.line + kMargin;
    }
    return l;
}

std::vector<FuzzyView::Label> FuzzyView::labels() const {
    const Layout l = layout();
    const QFontMetricsF fm(font());
    std::vector<Label> out;
    const double full = width() - 2 * kMargin;
    const auto title = [&](const QRectF& r, const QString& text) {
        out.push_back({QRectF(kMargin, r.top() - 1.5 * l.line, full, l.line),
                       fm.elidedText(text, Qt::ElideRight, full),
                       Qt::AlignLeft | Qt::AlignVCenter});
    };
    // A tick's label centred under x, kept inside the view; left out where it would
    // touch the label before it (a narrow view in large text).
    double lastRight = -1e9;
    const auto under = [&](const QRectF& r, double x, const QString& text) {
        const double tw = fm.horizontalAdvance(text) + 2;
        const double x0 = std::clamp(x - tw / 2, 0.0, std::max(0.0, width() - tw));
        if (x0 < lastRight + 2) return;
        lastRight = x0 + tw;
        out.push_back({QRectF(x0, r.bottom() + 1, tw, l.line), text, Qt::AlignCenter});
    };
    // The y axis: its name beside its top tick, 1 (0 is the x axis).
    const auto yAxis = [&](const QRectF& r, const QString& name) {
        const double x0 = kMargin, tw = r.left() - kTick - 2 - x0;
        out.push_back({QRectF(x0, r.top() - l.line / 2, tw, l.line), name + QStringLiteral(" 1"),
                       Qt::AlignRight | Qt::AlignVCenter});
        lastRight = -1e9;
    };
    const QString inputs[] = {QStringLiteral("q₁"), QStringLiteral("q₂")};
    const QString setNames[] = {QStringLiteral("A"), QStringLiteral("B")};
    const double now[] = {q1_, q2_};
    const QRectF ins[] = {l.in1, l.in2};
    const int n = params_.setsPerJoint;
    for (int k = 0; k < 2; ++k) {
        title(ins[k], tr("%1 [rad] = %2: sets %3%4…%3%5, upper solid, lower dashed")
                          .arg(inputs[k], number(now[k]), setNames[k], subscript(1), subscript(n)));
        yAxis(ins[k], QStringLiteral("μ"));
        for (const double u : {-params_.domain, 0.0, params_.domain})
            under(ins[k], toPixel(ins[k], params_.domain, u, 0).x(), number(u));
    }
    const auto rules = int(firings_.size());
    title(l.firings,
          tr("Firing intervals [f̲, f̄] of the %1 rules: IF q₁ is Aᵢ and q₂ is Bⱼ").arg(rules));
    yAxis(l.firings, QStringLiteral("f"));
    // The rules' names under their bars, every k-th when they would not fit.
    if (rules > 0) {
        const double w = l.firings.width() / rules;
        const QString widest = setNames[0] + subscript(n) + setNames[1] + subscript(n);
        const int every = std::max(1, int(std::ceil((fm.horizontalAdvance(widest) + 4) / w)));
        for (int i = 0; i < rules; i += every)
            under(l.firings, l.firings.left() + (i + 0.5) * w,
                  setNames[0] + subscript(i / n + 1) + setNames[1] + subscript(i % n + 1));
    }
    const double top = l.firings.bottom() + l.line + kMargin / 2;
    out.push_back({QRectF(kMargin, top, full, std::max(0.0, height() - top)), errorText(),
                   Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap});
    return out;
}

void FuzzyView::drawSets(QPainter& p, const QRectF& r, const std::vector<It2Set>& sets) const {
    const double d = params_.domain * 1.15;
    auto px = [&](double u, double mu) { return toPixel(r, params_.domain, u, mu); };
    p.setPen(palette().mid().color());
    p.drawLine(px(-d, 0), px(d, 0));
    p.drawLine(r.topLeft(), r.bottomLeft());
    p.drawLine(px(-d, 1.0) - QPointF(kTick, 0), px(-d, 1.0));
    for (const double u : {-params_.domain, 0.0, params_.domain})
        p.drawLine(px(u, 0), px(u, 0) + QPointF(0, kTick));
    for (const It2Set& s : sets) {
        QPainterPath upper, lower;
        for (int i = 0; i <= kCurveSamples; ++i) {
            const double u = -d + 2 * d * i / kCurveSamples;
            const QPointF a = px(u, s.mu_upper(u)), b = px(u, s.mu_lower(u));
            if (i == 0) {
                upper.moveTo(a);
                lower.moveTo(b);
            } else {
                upper.lineTo(a);
                lower.lineTo(b);
            }
        }
        // The footprint of uncertainty: the area between the upper and the lower function.
        QPainterPath fou = upper;
        fou.connectPath(lower.toReversed());
        fou.closeSubpath();
        p.fillPath(fou, kFootprint);
        p.strokePath(upper, QPen(kUpper, 1.5));
        p.strokePath(lower, QPen(kUpper, 1.0, Qt::DashLine));
    }
}

void FuzzyView::drawInput(QPainter& p, const QRectF& r, double x) const {
    const double xc = std::clamp(x, -params_.domain, params_.domain);
    p.setPen(QPen(kInput, 1.5));
    p.drawLine(toPixel(r, params_.domain, xc, 0), toPixel(r, params_.domain, xc, 1.05));
}

void FuzzyView::drawFirings(QPainter& p, const QRectF& r) const {
    const int n = int(firings_.size());
    if (n == 0) return;
    const double w = r.width() / n;
    p.setPen(palette().mid().color());
    p.drawRect(r);
    for (int i = 0; i < n; ++i) {
        const Firing& f = firings_[i];
        const double x = r.left() + (i + 0.2) * w;
        const QRectF bar(x, r.bottom() - f.upper * r.height(), 0.6 * w,
                         (f.upper - f.lower) * r.height());
        p.fillRect(QRectF(x, r.bottom() - f.lower * r.height(), 0.6 * w, f.lower * r.height()),
                   kUpper);
        p.fillRect(bar, kFootprint.darker(110));
    }
}

void FuzzyView::changeEvent(QEvent* e) {
    if (e->type() == QEvent::PaletteChange || e->type() == QEvent::StyleChange ||
        e->type() == QEvent::FontChange)
        sets_ = QPixmap();
    QWidget::changeEvent(e);
}

void FuzzyView::paintEvent(QPaintEvent*) {
    const Layout l = layout();
    const qreal dpr = devicePixelRatioF();
    if (sets_.size() != size() * dpr || sets_.devicePixelRatio() != dpr) {
        sets_ = QPixmap(size() * dpr);
        sets_.setDevicePixelRatio(dpr);
        sets_.fill(palette().base().color());
        QPainter bg(&sets_);
        bg.setRenderHint(QPainter::Antialiasing);
        drawSets(bg, l.in1, model_->rules().setsA());
        drawSets(bg, l.in2, model_->rules().setsB());
    }
    QPainter p(this);
    p.drawPixmap(0, 0, sets_);
    p.setRenderHint(QPainter::Antialiasing);
    drawInput(p, l.in1, q1_);
    drawInput(p, l.in2, q2_);
    drawFirings(p, l.firings);
    p.setPen(palette().text().color());
    for (const Label& t : labels()) p.drawText(t.rect, t.flags, t.text);
}

}  // namespace sa::ui
