#pragma once
/// @file ArmView.h
/// The arm in its vertical plane: links, the reference pose as a ghost, torque
/// arcs at the joints and the end-effector trace.

#include <QColor>
#include <QPointF>
#include <QWidget>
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

  protected:
    void paintEvent(QPaintEvent*) override;

  private:
    ArmModel model_;
    Sample sample_;
    bool haveSample_ = false;
    double lineScale_ = 1.0;
    std::deque<std::pair<double, QPointF>> trace_;
    std::vector<Ghost> ghosts_;
    QColor selected_;  // (t, tip position in m)
};

}  // namespace sa::ui
