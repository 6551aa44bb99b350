#include "ArmView.h"

#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>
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

void ArmView::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), palette().base());
    const double reach = model_.params().l1 + model_.params().l2;
    const double scale = 0.45 * std::min(width(), height()) / reach;  // px per m
    const QPointF base(width() / 2.0, height() / 2.0);
    // Arm coordinates: x right, y up (m); the screen's y points down.
    auto px = [&](const QPointF& m) { return base + QPointF(m.x() * scale, -m.y() * scale); };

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
    const double linkWidth = std::max(3.0, 0.04 * scale) * lineScale_;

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
    const double r = 1.8 * linkWidth;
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
        p.setPen(kTorque);
        // Beside the joint, kept inside the view however narrow it is.
        const QString label = QString("Γ%1 = %2 N·m").arg(j + 1).arg(sample_.tau[j], 0, 'f', 2);
        const double w = p.fontMetrics().horizontalAdvance(label);
        const double x = std::clamp(joints[j].x() + rad + 4, 2.0, std::max(2.0, width() - w - 2));
        p.drawText(QPointF(x, joints[j].y() - rad), label);
    }
}

}  // namespace sa::ui
