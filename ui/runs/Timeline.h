#pragma once
/// @file Timeline.h
/// The strip under the charts that spans the recorded history: drag it to look back
/// (the window pauses, every chart shows a cursor, every arm takes its pose there),
/// read the values at the cursor, and branch a new run from there.

#include <QColor>
#include <QString>
#include <QWidget>
#include <vector>

class QLabel;
class QPushButton;
class QScrollArea;
class QSlider;

namespace sa::ui {

/// One run's line of values at the cursor: its colour and name, then q, e, Γ and S.
struct CursorLine {
    QColor colour;
    QString name;
    QString values;
};

class Timeline : public QWidget {
    Q_OBJECT
  public:
    /// Lines of values shown at once; more runs scroll.
    static constexpr int kShownLines = 2;

    explicit Timeline(QWidget* parent = nullptr);

    /// The history's span, s, and its step (the slider moves by one control period).
    void setSpan(double t0, double t1, double dt);
    /// Shows the cursor at t without emitting scrubbed(); NaN: live (the handle at the end).
    void showCursor(double t);
    /// The values at the cursor, a line per run.
    void setValues(std::vector<CursorLine> lines);
    /// As shown (rich text, each line elided to the width), and whole (plain text).
    [[nodiscard]] QString values() const;
    [[nodiscard]] QString fullValues() const;
    [[nodiscard]] QSlider& slider() const { return *slider_; }

  signals:
    /// The user moved the handle to time t.
    void scrubbed(double t);
    void branchRequested();
    void liveRequested();

  protected:
    void resizeEvent(QResizeEvent* e) override;

  private:
    void showValues();
    [[nodiscard]] double timeOf(int value) const;

    QSlider* slider_ = nullptr;
    QLabel* time_ = nullptr;
    QLabel* values_ = nullptr;
    QScrollArea* valuesArea_ = nullptr;
    QPushButton* branch_ = nullptr;
    QPushButton* live_ = nullptr;
    std::vector<CursorLine> lines_;
    double t0_ = 0.0, dt_ = 1e-3;
    bool cursor_ = false;
};

}  // namespace sa::ui
