#pragma once
/// @file StatusLine.h
/// The status bar's one line: the latest message on the left, in a room of its own and cut
/// with "…" to it (whole in its tooltip), and the readouts (time, pace, RMS) on the right.
/// QStatusBar draws a message over whatever its permanent widgets leave, clipped mid-word
/// under them; this line fills the bar, so the bar draws none and the line shows it.

#include <QString>
#include <QWidget>

class QHBoxLayout;
class QLabel;
class QStatusBar;

namespace sa::ui {

class StatusLine : public QWidget {
    Q_OBJECT
  public:
    /// Fills `bar` (a permanent widget that stretches) and follows its messages.
    explicit StatusLine(QStatusBar& bar);

    /// Before the message (an alert that stays until it is hidden).
    void addLeft(QWidget* w);
    /// After the message, left to right; each keeps the width of its text.
    void addReadout(QLabel* readout);
    /// The message as the bar holds it (the label shows it cut to its width).
    [[nodiscard]] QString message() const { return message_; }

  protected:
    bool eventFilter(QObject* watched, QEvent* e) override;

  private:
    void setMessage(const QString& m);
    void showMessage();

    QHBoxLayout* layout_ = nullptr;
    QLabel* label_ = nullptr;
    QString message_;
};

}  // namespace sa::ui
