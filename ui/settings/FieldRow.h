#pragma once
/// @file FieldRow.h
/// One field of the settings panel: its editors on a line, and under them the field's own
/// notes: why a value was refused (until the field's next accepted edit) and that a change
/// applies at the next reset.

#include <QString>
#include <QWidget>

class QHBoxLayout;
class QLabel;

namespace sa::ui {

/// The editors' line and the notes under it; ParamRow and ChoiceRow fill the line.
class FieldRow : public QWidget {
    Q_OBJECT
  public:
    /// key is "section.name": the editors' object name, and the notes' with "/refusal" and
    /// "/resetNote".
    FieldRow(const QString& key, QWidget* parent = nullptr);

    /// Shows why the value was refused, under the field.
    void refuse(const QString& why);
    /// An edit of this field was accepted: the refusal goes.
    void accepted();
    /// The refusal shown under the field, or "".
    [[nodiscard]] QString refusal() const;
    /// Shows or hides "applies at the next reset" under the field.
    void setPendingReset(bool pending);

  protected:
    [[nodiscard]] QHBoxLayout* line() const { return line_; }

  private:
    QHBoxLayout* line_ = nullptr;
    QLabel* refusal_ = nullptr;
    QLabel* resetNote_ = nullptr;
};

}  // namespace sa::ui
