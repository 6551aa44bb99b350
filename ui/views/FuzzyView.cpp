#include "views/FuzzyView.h"

#include <QEvent>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>

namespace sa::ui {

namespace {
const QColor kUpper(0x1f, 0x77, 0xb4);
const QColor kFootprint(0x1f, 0x77, 0xb4, 50);
const QColor kInput(0xd6, 0x27, 0x28);
constexpr int kCurveSamples = 200;

// Where u (rad) and a membership grade mu fall in the rectangle of an input.
QPointF toPixel(const QRectF& r, double domain, double u, double mu) {
    const double d = domain * 1.15;
    return {r.left() + (u + d) / (2 * d) * r.width(), r.bottom() - mu * r.height()};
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

void FuzzyView::drawSets(QPainter& p, const QRectF& r, const std::vector<It2Set>& sets) const {
    const double d = params_.domain * 1.15;
    auto px = [&](double u, double mu) { return toPixel(r, params_.domain, u, mu); };
    p.setPen(palette().mid().color());
    p.drawLine(px(-d, 0), px(d, 0));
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

void FuzzyView::drawInput(QPainter& p, const QRectF& r, double x, const QString& name) const {
    const double xc = std::clamp(x, -params_.domain, params_.domain);
    p.setPen(QPen(kInput, 1.5));
    p.drawLine(toPixel(r, params_.domain, xc, 0), toPixel(r, params_.domain, xc, 1.05));
    p.setPen(palette().text().color());
    p.drawText(QRectF(r.left(), r.top() - 16, r.width(), 16), Qt::AlignLeft,
               tr("%1 = %2 rad  (upper solid, lower dashed)").arg(name).arg(x, 0, 'f', 3));
}

void FuzzyView::drawFirings(QPainter& p, const QRectF& r) const {
    const int n = int(firings_.size());
    if (n == 0) return;
    const double w = r.width() / n;
    p.setPen(palette().text().color());
    p.drawText(QRectF(r.left(), r.top() - 16, r.width(), 16), Qt::AlignLeft,
               tr("Firing intervals [f_lower, f_upper] of the %1 rules").arg(n));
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
    if (e->type() == QEvent::PaletteChange || e->type() == QEvent::StyleChange) sets_ = QPixmap();
    QWidget::changeEvent(e);
}

void FuzzyView::paintEvent(QPaintEvent*) {
    const double m = 8, h = (height() - 5 * 20 - 2 * m) / 3.0;
    const double w = width() - 2 * m;
    const QRectF in1(m, 20, w, h), in2(m, 2 * 20 + h, w, h);
    const qreal dpr = devicePixelRatioF();
    if (sets_.size() != size() * dpr || sets_.devicePixelRatio() != dpr) {
        sets_ = QPixmap(size() * dpr);
        sets_.setDevicePixelRatio(dpr);
        sets_.fill(palette().base().color());
        QPainter bg(&sets_);
        bg.setRenderHint(QPainter::Antialiasing);
        drawSets(bg, in1, model_->rules().setsA());
        drawSets(bg, in2, model_->rules().setsB());
    }
    QPainter p(this);
    p.drawPixmap(0, 0, sets_);
    p.setRenderHint(QPainter::Antialiasing);
    drawInput(p, in1, q1_, "q₁");
    drawInput(p, in2, q2_, "q₂");
    drawFirings(p, QRectF(m, 3 * 20 + 2 * h, w, h));
    // The model's error against the exact nominal one, here and over the domain.
    const Vec2 q(q1_, q2_);
    const ExactNominalModel exact(nominal_);
    const double dM = (model_->inertia(q) - exact.inertia(q)).cwiseAbs().maxCoeff();
    const double dG = (model_->gravity(q) - exact.gravity(q)).cwiseAbs().maxCoeff();
    p.setPen(palette().text().color());
    p.drawText(QRectF(m, 3 * 20 + 3 * h + 4, w, 40), Qt::AlignLeft | Qt::TextWordWrap,
               tr("Here: |M̂−M₀| = %1, |Ĝ−G₀| = %2 N·m.  Over the domain: max %3 / %4 N·m, "
                  "RMS %5 / %6 N·m")
                   .arg(dM, 0, 'g', 3)
                   .arg(dG, 0, 'g', 3)
                   .arg(error_.maxInertia, 0, 'g', 3)
                   .arg(error_.maxGravity, 0, 'g', 3)
                   .arg(error_.rmsInertia, 0, 'g', 3)
                   .arg(error_.rmsGravity, 0, 'g', 3));
}

}  // namespace sa::ui
