#include "ChoiceRow.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QSignalBlocker>

namespace sa::ui {

namespace {
QString str(std::string_view s) {
    return QString::fromUtf8(s.data(), qsizetype(s.size()));
}
}  // namespace

ChoiceRow::ChoiceRow(const QString& key, std::span<const std::string_view> options,
                     std::span<const std::string_view> titles, QWidget* parent)
    : FieldRow(key, parent) {
    combo_ = new QComboBox(this);
    combo_->setObjectName(key);
    // Long titles do not widen the panel: the list shows them whole when it opens.
    combo_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    combo_->setMinimumContentsLength(16);
    for (std::size_t i = 0; i < options.size(); ++i) {
        const QString name = str(options[i]);
        const QString title = i < titles.size() ? str(titles[i]) : QString();
        combo_->addItem(title.isEmpty() ? name : title + " (" + name + ")", name);
        if (!title.isEmpty()) combo_->setItemData(int(i), title, Qt::ToolTipRole);
    }
    connect(combo_, &QComboBox::currentIndexChanged, this,
            [this](int i) { emit chosen(combo_->itemData(i).toString()); });
    line()->addWidget(combo_, 1);
}

void ChoiceRow::display(std::string_view name) {
    const QSignalBlocker b(combo_);
    combo_->setCurrentIndex(combo_->findData(str(name)));
}

}  // namespace sa::ui
