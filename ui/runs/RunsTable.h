#pragma once
/// @file RunsTable.h
/// The Runs panel's table: one row per run, its name, whether it is shown, and the
/// core's metrics of each joint (sim/Metrics), sortable and exportable.

#include <QAbstractTableModel>
#include <QString>
#include <optional>

namespace sa::ui {

class RunList;

/// A table model over a RunList. Qt::DisplayRole gives the text, Qt::UserRole the value
/// to sort by (the number itself, so "1e-3" sorts below "2e-2"), the Shown column is
/// checkable, and the Run column is decorated with the run's colour.
class RunsTable : public QAbstractTableModel {
    Q_OBJECT
  public:
    enum Column {
        Name,
        Shown,
        Time,
        Rms1,
        Rms2,
        Late1,
        Late2,
        Chatter1,
        Chatter2,
        MaxTau1,
        MaxTau2,
        Energy1,
        Energy2,
        ColumnCount
    };

    explicit RunsTable(const RunList& runs, QObject* parent = nullptr);

    /// The list changed: rows came or went (structure) or only figures moved.
    void refresh(bool structure);

    [[nodiscard]] int rowCount(const QModelIndex& parent = {}) const override;
    [[nodiscard]] int columnCount(const QModelIndex& parent = {}) const override;
    [[nodiscard]] QVariant data(const QModelIndex& index, int role) const override;
    [[nodiscard]] QVariant headerData(int section, Qt::Orientation o, int role) const override;
    [[nodiscard]] Qt::ItemFlags flags(const QModelIndex& index) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role) override;

    /// The figure of a cell, none where it does not exist (max |e| before the window).
    [[nodiscard]] std::optional<double> value(int row, Column c) const;
    /// The run's id of a row.
    [[nodiscard]] int idAt(int row) const;

    /// The whole table as CSV (full precision, empty cells where a figure does not exist)
    /// and as a Markdown table, in the row order given (default: the runs' order).
    [[nodiscard]] QByteArray csv(const QList<int>& rows = {}) const;
    [[nodiscard]] QByteArray markdown(const QList<int>& rows = {}) const;

  signals:
    /// The user ticked or cleared a run's Shown box.
    void visibilityToggled(int id, bool shown);

  private:
    const RunList& runs_;
};

}  // namespace sa::ui
