#include "runs/RunsPanel.h"

#include <QFileDialog>
#include <QHeaderView>
#include <QMenu>
#include <QMessageBox>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QToolButton>
#include <QVBoxLayout>

#include "io/AtomicFile.h"
#include "runs/FlowRow.h"
#include "runs/FrozenColumn.h"
#include "runs/RunList.h"
#include "runs/RunsTable.h"

namespace sa::ui {

RunsPanel::RunsPanel(const RunList& runs, QWidget* parent) : QWidget(parent), runs_(runs) {
    table_ = new RunsTable(runs, this);
    sorted_ = new QSortFilterProxyModel(this);
    sorted_->setSourceModel(table_);
    sorted_->setSortRole(Qt::UserRole);
    sorted_->setDynamicSortFilter(true);
    view_ = new QTableView;
    view_->setObjectName("runsTable");
    view_->setModel(sorted_);
    view_->setSortingEnabled(true);
    view_->sortByColumn(-1, Qt::AscendingOrder);  // the runs' own order until a header is clicked
    view_->setSelectionBehavior(QAbstractItemView::SelectRows);
    view_->setSelectionMode(QAbstractItemView::SingleSelection);
    view_->verticalHeader()->hide();
    view_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    view_->setContextMenuPolicy(Qt::CustomContextMenu);
    // The names stay while the metrics scroll sideways; a long one never pushes them away.
    new FrozenColumn(view_);
    // A header and a row at least: the window still fits a 1280×720 screen; it scrolls.
    view_->setMinimumHeight(2 * view_->verticalHeader()->defaultSectionSize() + 6);

    compare_ = new QToolButton;
    compare_->setObjectName("compareWith");
    compare_->setText(tr("Compare with…"));
    compare_->setToolTip(tr("Adds a run of another law on the current scenario"));
    compare_->setPopupMode(QToolButton::InstantPopup);
    auto* menu = new QMenu(compare_);
    for (const ControllerEntry& e : controllers()) {
        QAction* a = menu->addAction(QString::fromUtf8(e.name.data(), qsizetype(e.name.size())));
        a->setToolTip(QString::fromUtf8(e.title.data(), qsizetype(e.title.size())));
        connect(a, &QAction::triggered, this, [this, k = e.kind] { emit compareWith(k); });
    }
    compare_->setMenu(menu);
    all_ = new QPushButton(tr("All controllers"));
    all_->setObjectName("allControllers");
    all_->setToolTip(tr("Every law on the current scenario, side by side: Table I live"));
    connect(all_, &QPushButton::clicked, this, &RunsPanel::allControllers);
    auto* solo = new QPushButton(tr("Solo"));
    solo->setToolTip(tr("Shows the selected run alone"));
    connect(solo, &QPushButton::clicked, this, [this] {
        if (const int id = currentId()) emit soloRequested(id);
    });
    auto* remove = new QPushButton(tr("Remove"));
    remove->setObjectName("removeRun");
    remove->setToolTip(tr("Removes the selected run and its history"));
    connect(remove, &QPushButton::clicked, this, [this] {
        if (const int id = currentId()) emit removeRequested(id);
    });
    auto* exportButton = new QToolButton;
    exportButton->setText(tr("Export table"));
    exportButton->setPopupMode(QToolButton::InstantPopup);
    auto* exportMenu = new QMenu(exportButton);
    exportMenu->addAction(tr("CSV…"), this, [this] { exportTable(false); });
    exportMenu->addAction(tr("Markdown…"), this, [this] { exportTable(true); });
    exportButton->setMenu(exportMenu);

    // On more rows when the panel is narrow (a tab beside the settings, larger text).
    auto* buttons = new FlowRow(4);
    for (QWidget* w : std::initializer_list<QWidget*>{compare_, all_, solo, remove, exportButton})
        buttons->addWidget(w);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 0, 2, 0);
    layout->setSpacing(2);
    layout->addLayout(buttons);
    layout->addWidget(view_, 1);

    connect(table_, &RunsTable::visibilityToggled, this, &RunsPanel::visibilityChanged);
    connect(view_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            [this](const QModelIndex& current) {
                const int id = table_->idAt(sorted_->mapToSource(current).row());
                if (id != 0 && id != shownId_) {
                    shownId_ = id;
                    emit runSelected(id);
                }
            });
    connect(view_, &QTableView::customContextMenuRequested, this, [this](const QPoint& at) {
        const int id = table_->idAt(sorted_->mapToSource(view_->indexAt(at)).row());
        if (id == 0) return;
        QMenu m;
        m.addAction(tr("Solo"), this, [this, id] { emit soloRequested(id); });
        m.addAction(tr("Remove"), this, [this, id] { emit removeRequested(id); });
        m.exec(view_->viewport()->mapToGlobal(at));
    });
}

void RunsPanel::refresh(bool structure) {
    table_->refresh(structure);
    if (structure) showSelected(shownId_);
}

void RunsPanel::showSelected(int id) {
    shownId_ = id;
    for (int row = 0; row < table_->rowCount(); ++row)
        if (table_->idAt(row) == id) {
            const QSignalBlocker block(view_->selectionModel());
            const QModelIndex i = sorted_->mapFromSource(table_->index(row, 0));
            view_->selectionModel()->setCurrentIndex(
                i, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
            return;
        }
}

void RunsPanel::setRoom(bool room) {
    compare_->setEnabled(room);
    all_->setEnabled(room);
}

QList<int> RunsPanel::shownOrder() const {
    QList<int> rows;
    for (int r = 0; r < sorted_->rowCount(); ++r)
        rows << sorted_->mapToSource(sorted_->index(r, 0)).row();
    return rows;
}

int RunsPanel::currentId() const {
    const QModelIndex i = view_->selectionModel()->currentIndex();
    return i.isValid() ? table_->idAt(sorted_->mapToSource(i).row()) : shownId_;
}

void RunsPanel::exportTable(bool markdown) {
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export the runs' table"), markdown ? "runs.md" : "runs.csv",
        markdown ? tr("Markdown (*.md)") : tr("CSV (*.csv)"));
    if (path.isEmpty()) return;
    QString error;
    const QByteArray bytes = markdown ? table_->markdown(shownOrder()) : table_->csv(shownOrder());
    if (!io::writeFileAtomically(path, bytes, &error))
        QMessageBox::warning(this, tr("Export the runs' table"), error);
}

}  // namespace sa::ui
