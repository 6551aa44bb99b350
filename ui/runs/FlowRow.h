#pragma once
/// @file FlowRow.h
/// A row of widgets that wraps onto further rows when it is narrower than their sum, as
/// words do in a paragraph: a row of buttons then never holds a narrow panel wide.

#include <QLayout>
#include <QList>

namespace sa::ui {

class FlowRow : public QLayout {
  public:
    explicit FlowRow(int spacing = 6);
    ~FlowRow() override;

    void addItem(QLayoutItem* item) override;
    [[nodiscard]] int count() const override { return int(items_.size()); }
    [[nodiscard]] QLayoutItem* itemAt(int i) const override;
    QLayoutItem* takeAt(int i) override;

    /// All items on one row.
    [[nodiscard]] QSize sizeHint() const override;
    /// The widest item: narrower than that nothing fits.
    [[nodiscard]] QSize minimumSize() const override;
    [[nodiscard]] Qt::Orientations expandingDirections() const override { return {}; }
    [[nodiscard]] bool hasHeightForWidth() const override { return true; }
    /// The height the rows take at this width.
    [[nodiscard]] int heightForWidth(int width) const override;
    void setGeometry(const QRect& r) override;

  private:
    /// Places the items in `r` row by row (only measures with `place` false); the height.
    int arrange(const QRect& r, bool place) const;

    QList<QLayoutItem*> items_;
    int gap_;
};

}  // namespace sa::ui
