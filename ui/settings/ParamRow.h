#pragma once
/// @file ParamRow.h
/// A numeric field as a slider and a spin box (or a box to tick for a yes/no switch), built
/// from its table row: the slider's scale, the decimals and the step follow the range and
/// the default.

#include "params/Param.h"
#include "settings/FieldRow.h"
#include "settings/SliderScale.h"

class QCheckBox;
class QDoubleSpinBox;
class QSlider;

namespace sa::ui {

/// The editors of one number.
class ParamRow : public FieldRow {
    Q_OBJECT
  public:
    /// Slider positions of a field that is not a whole number.
    static constexpr int kSliderSteps = 1000;

    ParamRow(const QString& key, const ParamInfo& info, double defaultValue, bool flag,
             QWidget* parent = nullptr);

    /// Shows v in the editors; emits nothing.
    void display(double v);
    [[nodiscard]] const SliderScale& scale() const { return scale_; }
    /// The width the spin box asks for (0 for a box to tick), and a width to give it: the
    /// rows of a section share one, so their sliders line up.
    [[nodiscard]] int spinWidthHint() const;
    void setSpinWidth(int width);

  signals:
    /// The user set v (not yet validated).
    void edited(double v);

  private:
    SliderScale scale_;
    QDoubleSpinBox* spin_ = nullptr;
    QSlider* slider_ = nullptr;
    QCheckBox* check_ = nullptr;
};

}  // namespace sa::ui
