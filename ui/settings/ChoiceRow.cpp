#include "settings/ChoiceRow.h"

#include <QAbstractItemView>
#include <QComboBox>
#include <QHBoxLayout>
#include <QSignalBlocker>
#include <QStyleOptionComboBox>
#include <QStylePainter>
#include <QWheelEvent>
#include <algorithm>

namespace sa::ui {

namespace {

QString str(std::string_view s) {
    return QString::fromUtf8(s.data(), qsizetype(s.size()));
}

// As the numbers' editors: the wheel scrolls the panel past the list until it has focus.
// A title too long for the box loses its middle, so the code at its end stays in sight:
// "Nonsingular fast terminal…model (nftsmc-t2)".
class FocusWheelCombo : public QComboBox {
  public:
    using QComboBox::QComboBox;

  protected:
    void paintEvent(QPaintEvent*) override {
        QStylePainter p(this);
        QStyleOptionComboBox opt;
        initStyleOption(&opt);
        p.drawComplexControl(QStyle::CC_ComboBox, opt);
        const QRect field =
            style()->subControlRect(QStyle::CC_ComboBox, &opt, QStyle::SC_ComboBoxEditField, this);
        opt.currentText = fontMetrics().elidedText(opt.currentText, Qt::ElideMiddle, field.width());
        p.drawControl(QStyle::CE_ComboBoxLabel, opt);
    }
    void wheelEvent(QWheelEvent* e) override {
        if (hasFocus())
            QComboBox::wheelEvent(e);
        else
            e->ignore();
    }
};

}  // namespace

ChoiceRow::ChoiceRow(const QString& key, std::span<const std::string_view> options,
                     std::span<const std::string_view> titles, QWidget* parent)
    : FieldRow(key, parent) {
    combo_ = new FocusWheelCombo(this);
    combo_->setFocusPolicy(Qt::StrongFocus);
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
    // The open list shows every title whole, however narrow the panel.
    combo_->view()->setMinimumWidth(combo_->view()->sizeHintForColumn(0) + 24);
    connect(combo_, &QComboBox::currentIndexChanged, this, [this](int i) {
        tellCurrent();
        emit chosen(combo_->itemData(i).toString());
    });
    line()->addWidget(combo_, 1);
}

void ChoiceRow::display(std::string_view name) {
    const QSignalBlocker b(combo_);
    combo_->setCurrentIndex(combo_->findData(str(name)));
    tellCurrent();
}

int ChoiceRow::longestOption() const {
    qsizetype n = 0;
    for (int i = 0; i < combo_->count(); ++i) n = std::max(n, combo_->itemText(i).size());
    return int(n);
}

// The list may be too narrow for the selected title: its tooltip gives it whole, above
// the row's own explanation.
void ChoiceRow::tellCurrent() {
    combo_->setToolTip("<b>" + combo_->currentText().toHtmlEscaped() + "</b><br>" + toolTip());
}

}  // namespace sa::ui
