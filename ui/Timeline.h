#pragma once
/// @file Timeline.h
/// The strip under the charts that spans the recorded history: drag it to look back
/// (the window pauses, every chart shows a cursor, every arm takes its pose there),
/// read the values at the cursor, and branch a new run from there.

#include <QWidget>

class QLabel;
class QPushButton;
class QSlider;

namespace sa::ui {

class Timeline : public QWidget {
    Q_OBJECT
  public:
    explicit Timeline(QWidget* parent = nullptr);

    /// The history's span, s, and its step (the slider moves by one control period).
    void setSpan(double t0, double t1, double dt);
    /// Shows the cursor at t without emitting scrubbed(); NaN: live (the handle at the end).
    void showCursor(double t);
    /// The values at the cursor, as rich text (one line per run).
    void setValues(const QString& html);
    [[nodiscard]] QString values() const;
    [[nodiscard]] QSlider& slider() const { return *slider_; }

  signals:
    /// The user moved the handle to time t.
    void scrubbed(double t);
    void branchRequested();
    void liveRequested();

  private:
    [[nodiscard]] double timeOf(int value) const;

    QSlider* slider_ = nullptr;
    QLabel* time_ = nullptr;
    QLabel* values_ = nullptr;
    QPushButton* branch_ = nullptr;
    QPushButton* live_ = nullptr;
    double t0_ = 0.0, dt_ = 1e-3;
    bool cursor_ = false;
};

}  // namespace sa::ui
