#pragma once
/// @file SteadyWidth.h
/// A button whose label changes (Run / Pause) keeps the width of its widest label, so the
/// buttons beside it stay where the pointer expects them.

#include <QObject>
#include <QStringList>

class QToolButton;

namespace sa::ui {

/// Sets `button`'s minimum width to the widest of `labels` now and again whenever its font
/// or style changes (the window's text size, presentation mode). Owned by the button.
class SteadyWidth : public QObject {
  public:
    SteadyWidth(QToolButton* button, QStringList labels);

  protected:
    bool eventFilter(QObject* watched, QEvent* e) override;

  private:
    void fit();

    QToolButton* button_;
    QStringList labels_;
};

}  // namespace sa::ui
