#include "settings/SectionBox.h"

#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QMouseEvent>
#include <QStyleOptionGroupBox>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>

#include "plot/Palette.h"

namespace sa::ui {

SectionBox::SectionBox(const QString& name, const QString& title, QWidget* parent)
    : QGroupBox(title, parent) {
    setObjectName(name);
    auto* column = new QVBoxLayout(this);
    column->setContentsMargins(6, 2, 6, 4);
    column->setSpacing(2);

    // The buttons sit on the title's line, beside and across from it (placeHeader), so a
    // folded section takes one line.
    fold_ = new QToolButton(this);
    fold_->setObjectName(name + "/fold");
    fold_->setAutoRaise(true);
    fold_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    fold_->setArrowType(Qt::DownArrow);
    fold_->setText(tr("Hide"));
    fold_->setToolTip(tr("Show or hide the fields of this section"));
    connect(fold_, &QToolButton::clicked, this, [this] { setCollapsed(!collapsed()); });
    defaults_ = new QToolButton(this);
    auto* defaults = defaults_;
    defaults->setObjectName(name + "/defaults");
    defaults->setAutoRaise(true);
    defaults->setText(tr("Defaults"));
    defaults->setToolTip(tr("Put every field of this section back to its default"));
    connect(defaults, &QToolButton::clicked, this, &SectionBox::defaultsRequested);

    note_ = new QLabel(this);
    note_->setObjectName(name + "/note");
    note_->setWordWrap(true);
    note_->setStyleSheet(colour::textIn(colour::kAlert));
    note_->hide();
    column->addWidget(note_);

    body_ = new QWidget(this);
    form_ = new QFormLayout(body_);
    form_->setContentsMargins(0, 0, 0, 0);
    form_->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    // A narrow panel (large text, a small screen) puts a field under its label rather
    // than cutting the field's unit off.
    form_->setRowWrapPolicy(QFormLayout::WrapLongRows);
    column->addWidget(body_);
}

void SectionBox::placeHeader() {
    QStyleOptionGroupBox opt;
    initStyleOption(&opt);
    const QRect title =
        style()->subControlRect(QStyle::CC_GroupBox, &opt, QStyle::SC_GroupBoxLabel, this);
    const int h = std::max(title.height(), fontMetrics().height()) + 2;
    // The fold button says "Hide" where the line has room for it, else shows its arrow.
    fold_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    if (title.right() + 6 + fold_->sizeHint().width() + 6 + defaults_->sizeHint().width() + 2 >
        width())
        fold_->setToolButtonStyle(Qt::ToolButtonIconOnly);
    for (QToolButton* b : {fold_, defaults_}) b->resize(b->sizeHint().width(), h);
    const int y = title.center().y() - h / 2;
    fold_->move(title.right() + 6, y);
    defaults_->move(width() - defaults_->sizeHint().width() - 2, y);
}

QSize SectionBox::minimumSizeHint() const {
    QStyleOptionGroupBox opt;
    initStyleOption(&opt);
    const QRect title =
        style()->subControlRect(QStyle::CC_GroupBox, &opt, QStyle::SC_GroupBoxLabel, this);
    // The header's line: the title, the fold button's arrow beside it and Defaults across.
    const int arrow = fontMetrics().height() + 8;
    const int header = title.right() + 6 + arrow + 6 + defaults_->sizeHint().width() + 2;
    return QGroupBox::minimumSizeHint().expandedTo(QSize(header, 0));
}

void SectionBox::resizeEvent(QResizeEvent* e) {
    QGroupBox::resizeEvent(e);
    placeHeader();
}

void SectionBox::mousePressEvent(QMouseEvent* e) {
    // A click on the title folds or opens the box, as its arrow does.
    QStyleOptionGroupBox opt;
    initStyleOption(&opt);
    const QRect title =
        style()->subControlRect(QStyle::CC_GroupBox, &opt, QStyle::SC_GroupBoxLabel, this);
    if (e->button() == Qt::LeftButton && title.contains(e->position().toPoint()))
        setCollapsed(!collapsed());
    else
        QGroupBox::mousePressEvent(e);
}

void SectionBox::setCollapsed(bool collapsed) {
    body_->setVisible(!collapsed);
    fold_->setArrowType(collapsed ? Qt::RightArrow : Qt::DownArrow);
    fold_->setText(collapsed ? tr("Show") : tr("Hide"));
    setFlat(collapsed);  // a folded section is its title line, without an empty frame
    placeHeader();
}

bool SectionBox::collapsed() const {
    return body_->isHidden();
}

void SectionBox::setNote(const QString& note) {
    note_->setText(note);
    note_->setVisible(!note.isEmpty());
}

}  // namespace sa::ui
