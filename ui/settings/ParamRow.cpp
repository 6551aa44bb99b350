#include "settings/ParamRow.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QSignalBlocker>
#include <QSlider>
#include <QWheelEvent>
#include <cmath>

#include "settings/NumberFormat.h"

namespace sa::ui {

namespace {

// The wheel scrolls the panel past a field, and turns the field only once it has focus: a
// gain does not change under the pointer on its way down the panel.
template <class Editor>
class FocusWheel : public Editor {
  public:
    using Editor::Editor;

  protected:
    void wheelEvent(QWheelEvent* e) override {
        if (this->hasFocus())
            Editor::wheelEvent(e);
        else
            e->ignore();
    }
};

}  // namespace

ParamRow::ParamRow(const QString& key, const ParamInfo& info, double def, bool flag,
                   QWidget* parent)
    : FieldRow(key, parent),
      scale_(SliderScale::forField(info, def, kSliderSteps, flag ? -1 : decimalsFor(info, def))) {
    if (flag) {
        check_ = new QCheckBox(this);
        check_->setObjectName(key);
        connect(check_, &QCheckBox::toggled, this, [this](bool on) { emit edited(on ? 1 : 0); });
        line()->addWidget(check_);
        line()->addStretch(1);
        return;
    }
    // The box holds only values its decimals can show and the range admits.
    const Range rg = shownRange(info, decimalsFor(info, def));
    spin_ = new FocusWheel<QDoubleSpinBox>(this);
    spin_->setFocusPolicy(Qt::StrongFocus);
    spin_->setObjectName(key);
    spin_->setDecimals(decimalsFor(info, def));
    spin_->setRange(std::isfinite(rg.min) ? rg.min : -1e9, std::isfinite(rg.max) ? rg.max : 1e9);
    spin_->setSingleStep(stepFor(info, def));
    spin_->setKeyboardTracking(false);
    spin_->setSuffix(info.unit.empty()
                         ? ""
                         : " " + QString::fromUtf8(info.unit.data(), qsizetype(info.unit.size())));
    slider_ = new FocusWheel<QSlider>(this);
    slider_->setOrientation(Qt::Horizontal);
    slider_->setFocusPolicy(Qt::StrongFocus);
    // A handle's travel to drag, however long the unit beside it.
    slider_->setMinimumWidth(fontMetrics().horizontalAdvance(QString(6, QChar('0'))));
    slider_->setObjectName(key + "/slider");
    slider_->setRange(0, scale_.steps());
    connect(spin_, &QDoubleSpinBox::valueChanged, this, [this](double v) { emit edited(v); });
    connect(slider_, &QSlider::valueChanged, this,
            [this](int pos) { spin_->setValue(scale_.valueAt(pos)); });
    line()->addWidget(slider_, 1);
    line()->addWidget(spin_);
}

int ParamRow::spinWidthHint() const {
    return spin_ ? spin_->sizeHint().width() : 0;
}

void ParamRow::setSpinWidth(int width) {
    if (spin_) spin_->setMinimumWidth(width);
}

void ParamRow::display(double v) {
    if (check_) {
        const QSignalBlocker b(check_);
        check_->setChecked(v != 0.0);
        return;
    }
    const QSignalBlocker b1(spin_), b2(slider_);
    spin_->setValue(v);
    // The handle stays where the user put it while it shows the value the spin box holds
    // (the box rounds to its decimals); it moves to v's place otherwise.
    const double here = scale_.valueAt(slider_->value());
    const double unit = std::pow(10.0, -spin_->decimals());
    if (std::abs(here - spin_->value()) > 0.5 * unit) slider_->setValue(scale_.positionOf(v));
}

}  // namespace sa::ui
