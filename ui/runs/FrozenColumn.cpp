#include "runs/FrozenColumn.h"

#include <QEvent>
#include <QFontMetrics>
#include <QHeaderView>
#include <QPixmap>
#include <QScrollBar>
#include <QStyle>
#include <QTableView>
#include <algorithm>

namespace sa::ui {

FrozenColumn::FrozenColumn(QTableView* table)
    : QObject(table), table_(table), frozen_(new QTableView(table)) {
    frozen_->setObjectName("frozenColumn");
    frozen_->setModel(table_->model());
    frozen_->setSelectionModel(table_->selectionModel());
    frozen_->setSelectionBehavior(table_->selectionBehavior());
    frozen_->setSelectionMode(table_->selectionMode());
    frozen_->setFocusPolicy(Qt::NoFocus);
    frozen_->setFrameShape(QFrame::NoFrame);
    // A right click on a name opens the table's menu (the views' viewports coincide there).
    frozen_->setContextMenuPolicy(table_->contextMenuPolicy());
    connect(frozen_, &QWidget::customContextMenuRequested, table_,
            &QWidget::customContextMenuRequested);
    frozen_->verticalHeader()->hide();
    frozen_->horizontalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    frozen_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    frozen_->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    frozen_->setVerticalScrollMode(QAbstractItemView::ScrollPerPixel);
    frozen_->setTextElideMode(Qt::ElideRight);
    // One line a name, cut with "…" (a wrapped name broke at its hyphen: "nfts…" over "t2").
    frozen_->setWordWrap(false);
    table_->setWordWrap(false);
    table_->setVerticalScrollMode(QAbstractItemView::ScrollPerPixel);
    table_->setHorizontalScrollMode(QAbstractItemView::ScrollPerPixel);
    table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Fixed);
    table_->viewport()->stackUnder(frozen_);
    // Sorting by the name from the frozen header sorts the table (its indicator shown on both).
    QHeaderView* header = table_->horizontalHeader();
    frozen_->horizontalHeader()->setSortIndicatorShown(header->isSortIndicatorShown());
    frozen_->horizontalHeader()->setSectionsClickable(true);
    connect(frozen_->horizontalHeader(), &QHeaderView::sectionClicked, table_, [this, header] {
        const bool up = header->sortIndicatorSection() == 0 &&
                        header->sortIndicatorOrder() == Qt::AscendingOrder;
        table_->sortByColumn(0, up ? Qt::DescendingOrder : Qt::AscendingOrder);
    });
    connect(header, &QHeaderView::sortIndicatorChanged, frozen_->horizontalHeader(),
            &QHeaderView::setSortIndicator);
    connect(frozen_->verticalScrollBar(), &QScrollBar::valueChanged, table_->verticalScrollBar(),
            &QScrollBar::setValue);
    connect(table_->verticalScrollBar(), &QScrollBar::valueChanged, frozen_->verticalScrollBar(),
            &QScrollBar::setValue);
    connect(header, &QHeaderView::sectionResized, this, [this](int section, int, int size) {
        if (section == 0) {
            frozen_->setColumnWidth(0, size);
            place();
        }
    });
    connect(table_->verticalHeader(), &QHeaderView::sectionResized, this,
            [this](int row, int, int size) { frozen_->setRowHeight(row, size); });
    QAbstractItemModel* model = table_->model();
    connect(model, &QAbstractItemModel::modelReset, this, &FrozenColumn::fit);
    connect(model, &QAbstractItemModel::rowsInserted, this, &FrozenColumn::fit);
    connect(model, &QAbstractItemModel::layoutChanged, this, &FrozenColumn::fit);
    connect(model, &QAbstractItemModel::dataChanged, this, [this](const QModelIndex& from) {
        if (from.column() == 0) fit();
    });
    table_->installEventFilter(this);
    fit();
    frozen_->show();
}

bool FrozenColumn::eventFilter(QObject* watched, QEvent* e) {
    if (watched == table_ && (e->type() == QEvent::Resize || e->type() == QEvent::Show ||
                              e->type() == QEvent::FontChange || e->type() == QEvent::StyleChange))
        fit();
    return false;
}

void FrozenColumn::fit() {
    frozen_->setFont(table_->font());
    const QAbstractItemModel* model = table_->model();
    for (int c = 1; c < model->columnCount(); ++c) frozen_->setColumnHidden(c, true);
    const int readable = 12 * table_->fontMetrics().averageCharWidth();
    const int cap = std::max(readable, table_->viewport()->width() / 3);
    // The widest name with its swatch, from the model (the view measures only the rows it
    // has drawn, none while it waits behind a tab).
    const QFontMetrics text(table_->font());
    const int margin = 2 * (table_->style()->pixelMetric(QStyle::PM_FocusFrameHMargin) + 1);
    int names = table_->horizontalHeader()->sectionSizeHint(0);
    for (int r = 0; r < model->rowCount(); ++r) {
        const QModelIndex i = model->index(r, 0);
        const QSize swatch = i.data(Qt::DecorationRole).value<QPixmap>().size();
        names = std::max(names,
                         text.horizontalAdvance(i.data().toString()) + swatch.width() + 3 * margin);
    }
    table_->setColumnWidth(0, std::min(names, cap));
    frozen_->setColumnWidth(0, table_->columnWidth(0));
    for (int r = 0; r < model->rowCount(); ++r) frozen_->setRowHeight(r, table_->rowHeight(r));
    place();
}

void FrozenColumn::place() {
    const int frame = table_->frameWidth();
    const int header = table_->horizontalHeader()->height();
    frozen_->horizontalHeader()->setFixedHeight(header);
    frozen_->setGeometry(table_->verticalHeader()->width() + frame, frame, table_->columnWidth(0),
                         table_->viewport()->height() + header);
}

}  // namespace sa::ui
