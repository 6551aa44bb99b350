#include "SectionBox.h"

#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QToolButton>
#include <QVBoxLayout>

namespace sa::ui {

SectionBox::SectionBox(const QString& name, const QString& title, QWidget* parent)
    : QGroupBox(title, parent) {
    setObjectName(name);
    auto* column = new QVBoxLayout(this);
    column->setContentsMargins(6, 2, 6, 4);
    column->setSpacing(2);

    auto* header = new QHBoxLayout;
    fold_ = new QToolButton(this);
    fold_->setObjectName(name + "/fold");
    fold_->setAutoRaise(true);
    fold_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    fold_->setArrowType(Qt::DownArrow);
    fold_->setText(tr("Hide"));
    fold_->setToolTip(tr("Show or hide the fields of this section"));
    connect(fold_, &QToolButton::clicked, this, [this] { setCollapsed(!collapsed()); });
    auto* defaults = new QToolButton(this);
    defaults->setObjectName(name + "/defaults");
    defaults->setAutoRaise(true);
    defaults->setText(tr("Defaults"));
    defaults->setToolTip(tr("Put every field of this section back to its default"));
    connect(defaults, &QToolButton::clicked, this, &SectionBox::defaultsRequested);
    header->addWidget(fold_);
    header->addStretch(1);
    header->addWidget(defaults);
    column->addLayout(header);

    note_ = new QLabel(this);
    note_->setObjectName(name + "/note");
    note_->setWordWrap(true);
    note_->setStyleSheet("color: #b00020;");
    note_->hide();
    column->addWidget(note_);

    body_ = new QWidget(this);
    form_ = new QFormLayout(body_);
    form_->setContentsMargins(0, 0, 0, 0);
    form_->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    column->addWidget(body_);
}

void SectionBox::setCollapsed(bool collapsed) {
    body_->setVisible(!collapsed);
    fold_->setArrowType(collapsed ? Qt::RightArrow : Qt::DownArrow);
    fold_->setText(collapsed ? tr("Show") : tr("Hide"));
}

bool SectionBox::collapsed() const {
    return body_->isHidden();
}

void SectionBox::setNote(const QString& note) {
    note_->setText(note);
    note_->setVisible(!note.isEmpty());
}

}  // namespace sa::ui
