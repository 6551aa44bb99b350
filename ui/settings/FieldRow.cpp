#include "settings/FieldRow.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QVBoxLayout>

#include "plot/Palette.h"

namespace sa::ui {

FieldRow::FieldRow(const QString& key, QWidget* parent) : QWidget(parent) {
    auto* column = new QVBoxLayout(this);
    column->setContentsMargins(0, 0, 0, 0);
    column->setSpacing(2);
    line_ = new QHBoxLayout;
    line_->setContentsMargins(0, 0, 0, 0);
    column->addLayout(line_);
    refusal_ = new QLabel(this);
    refusal_->setObjectName(key + "/refusal");
    refusal_->setWordWrap(true);
    refusal_->setStyleSheet(colour::textIn(colour::kAlert));
    refusal_->hide();
    column->addWidget(refusal_);
    resetNote_ = new QLabel(tr("⟲ applies at the next reset"), this);
    resetNote_->setObjectName(key + "/resetNote");
    resetNote_->setStyleSheet(colour::textIn(colour::kWaiting));
    resetNote_->hide();
    column->addWidget(resetNote_);
}

void FieldRow::refuse(const QString& why) {
    refusal_->setText(why);
    refusal_->show();
}

void FieldRow::accepted() {
    refusal_->clear();
    refusal_->hide();
}

QString FieldRow::refusal() const {
    return refusal_->isHidden() ? QString() : refusal_->text();
}

void FieldRow::setPendingReset(bool pending) {
    resetNote_->setVisible(pending);
}

}  // namespace sa::ui
