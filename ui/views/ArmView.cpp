#include "views/ArmView.h"

#include <QFontMetricsF>
#include <QPainter>
#include <QPainterPath>
#include <QPainterPathStroker>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace sa::ui {

namespace {
// Torque arcs span this many degrees per N·m, up to a full turn minus a gap.
constexpr double kDegreesPerNm = 6.0;
constexpr double kMaxArcDegrees = 330.0;
const QColor kLink(0x33, 0x33, 0x33);
const QColor kGhost(0x1f, 0x77, 0xb4, 90);
const QColor kTrace(0x2c, 0xa0, 0x2c);
const QColor kTorque(0xff, 0x7f, 0x0e);
// The end-effector trace fades in this many steps.
constexpr std::size_t kTraceBands = 16;

QPointF toPoint(const Vec2& v) {
    return {v.x(), v.y()};
}
}  // namespace

ArmView::ArmView(QWidget* parent) : QWidget(parent) {
    setMinimumSize(220, 220);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void ArmView::setArm(const ArmParams& arm) {
    model_ = ArmModel(arm);
    update();
}

void ArmView::setSample(const Sample& s) {
    sample_ = s;
    haveSample_ = true;
    const auto [elbow, tip] = model_.forwardKinematics(Vec2(s.q[0], s.q[1]));
    (void)elbow;
    trace_.emplace_back(s.t, toPoint(tip));
    while (!trace_.empty() && trace_.front().first < s.t - kTraceSeconds) trace_.pop_front();
    update();
}

void ArmView::setGhosts(std::vector<Ghost> ghosts, const QColor& selected) {
    ghosts_ = std::move(ghosts);
    selected_ = selected;
    update();
}

void ArmView::setLineScale(double k) {
    lineScale_ = k;
    update();
}

void ArmView::clearTrace() {
    trace_.clear();
    haveSample_ = false;
    update();
}

// Arm coordinates: x right, y up (m); the screen's y points down.
ArmView::Frame ArmView::frame() const {
    Frame f;
    const double reach = model_.params().l1 + model_.params().l2;
    f.scale = 0.45 * std::min(width(), height()) / reach;
    f.base = QPointF(width() / 2.0, height() / 2.0);
    f.linkWidth = std::max(3.0, 0.04 * f.scale) * lineScale_;
    f.r = 1.8 * f.linkWidth;
    const auto [elbow, tip] = model_.forwardKinematics(Vec2(sample_.q[0], sample_.q[1]));
    f.elbow = f.px(toPoint(elbow));
    f.tip = f.px(toPoint(tip));
    return f;
}

std::array<QString, 2> ArmView::torqueLabels() const {
    std::array<QString, 2> out;
    for (int j = 0; j < 2; ++j)
        out[j] = QString("Γ%1 = %2 N·m").arg(j + 1).arg(sample_.tau[j], 0, 'f', 2);
    return out;
}

QPainterPath ArmView::armShape() const {
    QPainterPath shape;
    if (!haveSample_) return shape;
    const Frame f = frame();
    QPainterPathStroker stroke;
    stroke.setWidth(f.linkWidth);
    stroke.setCapStyle(Qt::RoundCap);
    const auto arm = [&](const Vec2& q, double disc) {
        const auto [e, t] = model_.forwardKinematics(q);
        QPainterPath links(f.base);
        links.lineTo(f.px(toPoint(e)));
        links.lineTo(f.px(toPoint(t)));
        shape.addPath(stroke.createStroke(links));
        if (disc > 0) {
            shape.addEllipse(f.px(toPoint(e)), disc, disc);
            shape.addEllipse(f.px(toPoint(t)), disc, disc);
        }
    };
    arm(Vec2(sample_.qd[0], sample_.qd[1]), 0.0);  // the reference pose: links only
    for (const Ghost& g : ghosts_) arm(Vec2(g.sample.q[0], g.sample.q[1]), 1.4 * f.linkWidth);
    arm(Vec2(sample_.q[0], sample_.q[1]), f.r);
    shape.addRect(QRectF(f.base - QPointF(f.r, f.r), QSizeF(2 * f.r, 2 * f.r)));
    return shape.simplified();
}

// A legend of two lines in a corner of the view, the first of bottom left, bottom right, top
// left and top right (under the time) that no arm covers: fixed while the arms leave it
// clear, so the eye finds it in the same place; the one least covered if none is clear.
std::array<QRectF, 2> ArmView::torqueLabelRects() const {
    const QFontMetricsF fm(font());
    const std::array<QString, 2> labels = torqueLabels();
    const double pad = 3.0, margin = 4.0, lineHeight = fm.height() + 2.0;
    const QSizeF line0(fm.horizontalAdvance(labels[0]) + 2 * pad, lineHeight);
    const QSizeF line1(fm.horizontalAdvance(labels[1]) + 2 * pad, lineHeight);
    const double w = std::max(line0.width(), line1.width()), h = 2 * lineHeight;
    const double top = margin + fm.height() + 2.0;  // under "t = … s"
    const double left = margin, right = width() - margin - w, bottom = height() - margin - h;
    const QPointF corners[4] = {{left, bottom}, {right, bottom}, {left, top}, {right, top}};
    const QPainterPath arms = armShape();
    std::array<QRectF, 2> best;
    double bestCover = std::numeric_limits<double>::infinity();
    for (const QPointF& c : corners) {
        const QRectF box(c, QSizeF(w, h));
        double cover = 0.0;
        if (arms.intersects(box)) {
            QPainterPath b;
            b.addRect(box);
            const QRectF hit = arms.intersected(b).boundingRect();
            cover = std::max(1.0, hit.width() * hit.height());
        }
        if (cover < bestCover) {
            bestCover = cover;
            best = {QRectF(c, line0), QRectF(c + QPointF(0, lineHeight), line1)};
        }
        if (cover == 0.0) break;
    }
    return best;
}

void ArmView::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), palette().base());
    const double reach = model_.params().l1 + model_.params().l2;
    const Frame f = frame();
    const double scale = f.scale;
    const QPointF base = f.base;
    auto px = [&](const QPointF& m) { return f.px(m); };

    // The reachable disc and the upward vertical (q = 0) for orientation.
    p.setPen(QPen(palette().mid().color(), lineScale_, Qt::DotLine));
    p.drawEllipse(base, reach * scale, reach * scale);
    p.drawLine(base, px({0.0, reach}));
    p.setPen(palette().text().color());
    p.drawText(QRectF(0, 4, width() - 6, 2 * p.fontMetrics().height()), Qt::AlignRight,
               tr("t = %1 s").arg(sample_.t, 0, 'f', 2));
    if (!haveSample_) return;

    const auto [elbow, tip] = model_.forwardKinematics(Vec2(sample_.q[0], sample_.q[1]));
    const auto [gElbow, gTip] = model_.forwardKinematics(Vec2(sample_.qd[0], sample_.qd[1]));
    const double linkWidth = f.linkWidth;

    // Reference pose, as a ghost behind the arm.
    p.setPen(QPen(kGhost, linkWidth, Qt::SolidLine, Qt::RoundCap));
    p.drawPolyline(QList<QPointF>{px({0, 0}), px(toPoint(gElbow)), px(toPoint(gTip))});

    // End-effector trace, fading with age: in kTraceBands polylines of one opacity each
    // (steps of 0.05 in alpha, which the eye does not tell apart), where a line per
    // segment cost a stroke and a fill each, ~180 of them.
    const std::size_t n = trace_.size();
    for (std::size_t band = 0; n > 1 && band < kTraceBands; ++band) {
        const std::size_t from = 1 + band * (n - 1) / kTraceBands;
        const std::size_t to = 1 + (band + 1) * (n - 1) / kTraceBands;  // segments [from, to)
        if (from >= to) continue;
        QPolygonF line;
        line.reserve(qsizetype(to - from + 1));
        for (std::size_t i = from - 1; i < to; ++i) line << px(trace_[i].second);
        QColor c = kTrace;
        c.setAlphaF(0.15 + 0.85 * 0.5 * double(from + to - 1) / double(n));  // its middle
        p.setPen(QPen(c, 2 * lineScale_, Qt::SolidLine, Qt::FlatCap, Qt::RoundJoin));
        p.drawPolyline(line);
    }

    // The other runs, translucent in their colours, behind the selected one.
    for (const Ghost& g : ghosts_) {
        const auto [e, t] = model_.forwardKinematics(Vec2(g.sample.q[0], g.sample.q[1]));
        QColor c = g.colour;
        c.setAlpha(110);
        p.setPen(QPen(c, linkWidth, Qt::SolidLine, Qt::RoundCap));
        p.setBrush(c);
        p.drawPolyline(QList<QPointF>{px({0, 0}), px(toPoint(e)), px(toPoint(t))});
        const double gr = 1.4 * linkWidth;
        p.drawEllipse(px(toPoint(e)), gr, gr);
        p.drawEllipse(px(toPoint(t)), gr, gr);
    }

    // The links and the point masses at their tips (section V).
    const QColor link = selected_.isValid() ? selected_ : kLink;
    p.setPen(QPen(link, linkWidth, Qt::SolidLine, Qt::RoundCap));
    p.drawPolyline(QList<QPointF>{px({0, 0}), px(toPoint(elbow)), px(toPoint(tip))});
    p.setBrush(link);
    const double r = f.r;
    p.drawEllipse(px(toPoint(elbow)), r, r);
    p.drawEllipse(px(toPoint(tip)), r, r);
    p.setBrush(palette().base());
    p.drawRect(QRectF(base - QPointF(r, r), QSizeF(2 * r, 2 * r)));

    // Torque arcs point the way the torque turns the link: q is measured from the
    // upward vertical towards +x, so positive Γ turns clockwise on screen.
    const QPointF joints[2] = {px({0, 0}), px(toPoint(elbow))};
    for (int j = 0; j < 2; ++j) {
        const double deg =
            std::clamp(sample_.tau[j] * kDegreesPerNm, -kMaxArcDegrees, kMaxArcDegrees);
        if (std::abs(deg) < 1.0) continue;
        const double rad = 3.5 * r;
        const QRectF box(joints[j] - QPointF(rad, rad), QSizeF(2 * rad, 2 * rad));
        p.setPen(QPen(kTorque, 2.5 * lineScale_));
        p.setBrush(Qt::NoBrush);
        const double start = 90.0;  // Qt angles: degrees counter-clockwise from 3 o'clock
        const double sweep = -deg;  // Qt's positive sweep is counter-clockwise
        p.drawArc(box, int(start * 16), int(sweep * 16));
        const double end = (start + sweep) * std::numbers::pi / 180.0;
        const QPointF tipPt = joints[j] + QPointF(rad * std::cos(end), -rad * std::sin(end));
        const double dir = sweep > 0 ? 1.0 : -1.0;  // tangent of the arc at its end
        const QPointF tangent(-std::sin(end) * dir, -std::cos(end) * dir);
        const QPointF normal(tangent.y(), -tangent.x());
        QPainterPath head;
        head.moveTo(tipPt + 6 * tangent);
        head.lineTo(tipPt - 4 * tangent + 4 * normal);
        head.lineTo(tipPt - 4 * tangent - 4 * normal);
        head.closeSubpath();
        p.fillPath(head, kTorque);
    }
    // The labels last, over everything, where torqueLabelRects() puts them, on the view's
    // background (the trace and the reachable disc may pass there).
    const std::array<QString, 2> labels = torqueLabels();
    const std::array<QRectF, 2> boxes = torqueLabelRects();
    QColor back = palette().base().color();
    back.setAlpha(220);
    p.setPen(Qt::NoPen);
    p.setBrush(back);
    for (const QRectF& b : boxes) p.drawRect(b);
    p.setPen(kTorque);
    for (int j = 0; j < 2; ++j)
        p.drawText(boxes[j].adjusted(3, 0, -3, 0), Qt::AlignLeft | Qt::AlignVCenter, labels[j]);
}

}  // namespace sa::ui
