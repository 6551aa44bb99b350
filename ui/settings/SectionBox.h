#pragma once
/// @file SectionBox.h
/// One section of the settings panel: a titled box whose fields fold away under its
/// header, with a button that puts the section's defaults back.

#include <QGroupBox>

class QFormLayout;
class QLabel;
class QToolButton;

namespace sa::ui {

/// A section's box: header (fold, defaults), a note for the section, and its fields.
class SectionBox : public QGroupBox {
    Q_OBJECT
  public:
    /// name is the section's key ("disturbance"): the box's object name, and its buttons'
    /// with "/fold" and "/defaults".
    SectionBox(const QString& name, const QString& title, QWidget* parent = nullptr);

    /// The fields' form.
    [[nodiscard]] QFormLayout* form() const { return form_; }
    /// Folds the fields away (the header stays) or shows them.
    void setCollapsed(bool collapsed);
    [[nodiscard]] bool collapsed() const;
    /// Shows a message about the whole section ("" hides it).
    void setNote(const QString& note);
    /// Room for the header's title and buttons too.
    [[nodiscard]] QSize minimumSizeHint() const override;

  signals:
    /// The user asked for the section's defaults.
    void defaultsRequested();

  protected:
    void resizeEvent(QResizeEvent* e) override;
    void mousePressEvent(QMouseEvent* e) override;

  private:
    void placeHeader();

    QToolButton* fold_ = nullptr;
    QToolButton* defaults_ = nullptr;
    QWidget* body_ = nullptr;
    QFormLayout* form_ = nullptr;
    QLabel* note_ = nullptr;
};

}  // namespace sa::ui
