#pragma once
/// @file ArmView.h
/// The arm in its vertical plane: links, the reference pose as a ghost, torque
/// arcs at the joints and the end-effector trace.

#include <QColor>
#include <QPainterPath>
#include <QPointF>
#include <QRectF>
#include <QWidget>
#include <array>
#include <deque>
#include <vector>

#include "dynamics/ArmModel.h"
#include "sim/Sample.h"

namespace sa::ui {

class ArmView : public QWidget {
    Q_OBJECT
  public:
    /// How long the end-effector trace lasts, s of sim time.
    static constexpr double kTraceSeconds = 3.0;

    explicit ArmView(QWidget* parent = nullptr);

    /// The drawn geometry (nominal link lengths).
    void setArm(const ArmParams& arm);
    /// The pose and torques of the latest sample; the trace grows with each call.
    void setSample(const Sample& s);
    void clearTrace();
    /// Other runs' arms, drawn translucent in their colours behind the one of setSample();
    /// an invalid colour for that one draws it in the usual dark grey.
    struct Ghost {
        Sample sample;
        QColor colour;
    };
    void setGhosts(std::vector<Ghost> ghosts, const QColor& selected = {});
    [[nodiscard]] const std::vector<Ghost>& ghosts() const { return ghosts_; }
    /// Pens this many times their width (presentation mode: thicker lines).
    void setLineScale(double k);
    [[nodiscard]] double lineScale() const { return lineScale_; }
    /// The sample drawn, if any.
    [[nodiscard]] bool hasSample() const { return haveSample_; }
    [[nodiscard]] const Sample& sample() const { return sample_; }
    [[nodiscard]] QSize sizeHint() const override { return {360, 360}; }

    /// What the view draws of the arms, in its pixels: every run's links (of their width)
    /// and joint discs, and the reference pose's links; empty without a sample.
    [[nodiscard]] QPainterPath armShape() const;
    /// Where the labels Γ1 and Γ2 are drawn, in the view's pixels (drawn last, over all).
    [[nodiscard]] std::array<QRectF, 2> torqueLabelRects() const;

  protected:
    void paintEvent(QPaintEvent*) override;

  private:
    // The view's scale and the selected arm's points, px, for the size and sample now.
    struct Frame {
        QPointF base, elbow, tip;
        double scale = 1.0;      // px per m
        double linkWidth = 3.0;  // px
        double r = 5.4;          // the joint discs' radius, px
        [[nodiscard]] QPointF px(const QPointF& m) const {
            return base + QPointF(m.x() * scale, -m.y() * scale);
        }
    };
    [[nodiscard]] Frame frame() const;
    [[nodiscard]] std::array<QString, 2> torqueLabels() const;

    ArmModel model_;
    Sample sample_;
    bool haveSample_ = false;
    double lineScale_ = 1.0;
    std::deque<std::pair<double, QPointF>> trace_;
    std::vector<Ghost> ghosts_;
    QColor selected_;  // (t, tip position in m)
};

}  // namespace sa::ui
