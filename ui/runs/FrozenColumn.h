#pragma once
/// @file FrozenColumn.h
/// The Runs table's first column (the run's colour and name) stays in place while the
/// metrics scroll sideways under it, as a spreadsheet's frozen column: a second view of
/// the same model and selection, showing that column only, laid over the table's left
/// edge. Its width is the names' but at most a third of the table's (kept at a readable
/// minimum), a longer name cut with "…" (whole in its tooltip), so a long name never
/// pushes the metrics out of view.

#include <QObject>

class QTableView;

namespace sa::ui {

class FrozenColumn : public QObject {
  public:
    /// Freezes `table`'s column 0; owned by the table.
    explicit FrozenColumn(QTableView* table);

    /// The view that draws the frozen column (over the table's own).
    [[nodiscard]] QTableView& view() const { return *frozen_; }

  protected:
    bool eventFilter(QObject* watched, QEvent* e) override;

  private:
    /// Column 0's width from the names and the table's width; the others hidden in the
    /// frozen view (again after a model reset).
    void fit();
    void place();

    QTableView* table_;
    QTableView* frozen_;
};

}  // namespace sa::ui
