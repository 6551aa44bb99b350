#pragma once
/// @file LessonPanel.h
/// The paragraph of the open lesson beside the charts, with Start again, Previous and Next.

#include <QWidget>

class QLabel;
class QPushButton;
class QTextBrowser;

namespace sa::ui {

class LessonPanel : public QWidget {
    Q_OBJECT
  public:
    explicit LessonPanel(QWidget* parent = nullptr);
    /// Shows lessons()[index]; Previous and Next go to its neighbours.
    void show(int index);
    [[nodiscard]] int index() const { return index_; }
    /// The paragraph as shown (plain text).
    [[nodiscard]] QString text() const;

  signals:
    /// Asks the window to set up lessons()[index] (again, for Start again).
    void openRequested(int index);

  private:
    int index_ = -1;
    QLabel* position_ = nullptr;
    QTextBrowser* text_ = nullptr;
    QPushButton* previous_ = nullptr;
    QPushButton* next_ = nullptr;
};

}  // namespace sa::ui
