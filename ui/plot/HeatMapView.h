#pragma once
/// @file HeatMapView.h
/// One metric of a 2-D sweep grid as coloured cells, for one controller: the
/// robustness-map figure of `slidingarm sweep --plots` and the window's Robustness map.
/// Diverged and refused points are drawn as such (hatched, grey), never as a colour of
/// the scale.

#include <QString>
#include <QWidget>

#include <functional>
#include <optional>
#include <vector>

namespace sa::ui {

/// What a grid cell holds.
enum class CellKind : unsigned char { Value, Diverged, Refused, Missing };

/// The cells of one heat map, row iy (the second varied field) by column ix (the first).
struct HeatMapData {
    QString title, xLabel, yLabel;
    QString valueLabel, valueUnit;  ///< what a cell's value is, "RMS error", and its unit
    std::vector<double> x, y;       ///< the grid's values along each axis, increasing
    std::vector<double> value;      ///< value[iy * x.size() + ix], read when the kind is Value
    std::vector<CellKind> kind;
    [[nodiscard]] std::size_t index(std::size_t ix, std::size_t iy) const {
        return iy * x.size() + ix;
    }
};

/// The colour scale several maps share, so that one colour means one value in all.
struct ColourScale {
    double lo = 0.0, hi = 1.0;
    bool log = false;  ///< logarithmic: chosen when the values span more than two decades
    /// The scale over every Value cell of the maps (log when all are > 0 and hi/lo > 100).
    static ColourScale over(const std::vector<const HeatMapData*>& maps);
    /// 0 at lo, 1 at hi, clamped.
    [[nodiscard]] double position(double v) const;
};

/// The colour at position u in [0, 1]: a perceptually ordered dark-blue to yellow ramp.
[[nodiscard]] QColor rampColour(double u);

class HeatMapView : public QWidget {
  public:
    explicit HeatMapView(QWidget* parent = nullptr);
    void setData(HeatMapData data, ColourScale scale);
    [[nodiscard]] const HeatMapData& data() const { return data_; }
    /// The cell under a point of the widget, if any.
    [[nodiscard]] std::optional<std::size_t> cellAt(QPoint p) const;
    /// The text a hover shows for a cell: both varied values and the value or status.
    [[nodiscard]] QString cellText(std::size_t cell) const;
    /// A tick of an axis: the value it names, its label and where it stands, px along the
    /// widget's x (or y).
    struct AxisTick {
        double value;
        QString label;
        double px;
    };
    /// The ticks of the x (or y) axis as drawn.
    [[nodiscard]] std::vector<AxisTick> ticks(bool x) const;
    /// Called with the cell a click lands on.
    std::function<void(std::size_t cell)> onClick;

  protected:
    void paintEvent(QPaintEvent*) override;
    bool event(QEvent* e) override;  // tooltips
    void mousePressEvent(QMouseEvent* e) override;

  private:
    [[nodiscard]] QRectF gridRect() const;
    HeatMapData data_;
    ColourScale scale_;
};

}  // namespace sa::ui
