#pragma once
/// @file RunsPanel.h
/// The Runs dock: one row per run (colour, name, shown, live metrics), the buttons that
/// add runs (Compare with…, All controllers), show one alone, remove one, and export
/// the table.

#include <QWidget>

#include "control/ControllerRegistry.h"

class QSortFilterProxyModel;
class QTableView;
class QPushButton;
class QToolButton;

namespace sa::ui {

class RunList;
class RunsTable;

class RunsPanel : public QWidget {
    Q_OBJECT
  public:
    explicit RunsPanel(const RunList& runs, QWidget* parent = nullptr);

    /// After each batch: structure when runs came or went.
    void refresh(bool structure);
    /// Selects the run's row (without emitting runSelected).
    void showSelected(int id);
    /// Enables the buttons that add runs while the set has room.
    void setRoom(bool room);

    [[nodiscard]] RunsTable& table() const { return *table_; }
    [[nodiscard]] QTableView& view() const { return *view_; }
    /// The row order as shown (sorted), as rows of table().
    [[nodiscard]] QList<int> shownOrder() const;

  signals:
    void compareWith(sa::ControllerKind kind);
    void allControllers();
    void runSelected(int id);
    void visibilityChanged(int id, bool shown);
    void soloRequested(int id);
    void removeRequested(int id);

  private:
    int currentId() const;
    void exportTable(bool markdown);

    const RunList& runs_;
    RunsTable* table_ = nullptr;
    QSortFilterProxyModel* sorted_ = nullptr;
    QTableView* view_ = nullptr;
    QToolButton* compare_ = nullptr;
    QPushButton* all_ = nullptr;
    int shownId_ = 0;
};

}  // namespace sa::ui
