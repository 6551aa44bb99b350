#pragma once
/// @file SweepFigures.h
/// The figures of a finished sweep, drawn with the window's chart code into PNG and
/// SVG files: per metric, a heat map of every controller over a 2-D grid (one colour
/// scale for all), curves of every controller over a 1-D grid, and the fraction of runs
/// meeting a spec with its 95 % Clopper–Pearson interval. Each metric is the worse of
/// the two joints.

#include <QString>

#include <array>
#include <map>
#include <string>
#include <vector>

#include "io/SweepCsv.h"
#include "plot/HeatMapView.h"
#include "run/Spec.h"

namespace sa::ui {

/// The metrics drawn, with their titles and units: the core's metric table, in its order.
struct FigureMetric {
    const char* name;   ///< the sweep.csv column
    const char* title;  ///< "label (unit)"
};
[[nodiscard]] const std::array<FigureMetric, kMetricCount>& figureMetrics();

/// Grids of more points than this are not drawn (a map has fewer pixels than cells).
inline constexpr std::size_t kMaxFigurePoints = 250'000;

class SweepFigures {
  public:
    /// varied: the sweep's varied fields; axisCounts: the grid's count per field, or
    /// empty for Monte Carlo draws (no map, no curve: only the spec figure).
    SweepFigures(std::vector<std::string> varied, std::vector<std::size_t> axisCounts);
    /// Takes one row of sweep.csv.
    void add(const io::SweepRow& row);
    /// The heat map of metric m (index into figureMetrics()) for controller k, over the
    /// grid's two axes of more than one value; empty when the grid is not 2-D.
    [[nodiscard]] HeatMapData heatMap(ControllerKind k, std::size_t m) const;
    /// Writes heatmap-METRIC, curve-METRIC (as the grid allows) and, with a spec,
    /// spec-fraction, each .png and .svg, into dir; false with *error on failure.
    /// Needs a QApplication.
    bool write(const QString& dir, const std::string& specText,
               const std::map<ControllerKind, SpecCount>& counts, QString* error) const;

  private:
    struct Cell {
        CellKind kind = CellKind::Missing;
        std::array<double, kMetricCount> worst{};  ///< per figure metric, the worse joint
        std::array<bool, kMetricCount> has{};      ///< the figure exists on every joint so far
    };
    [[nodiscard]] std::vector<std::size_t> drawnAxes() const;
    bool writeMaps(const QString& dir, QString* error) const;
    bool writeCurves(const QString& dir, QString* error) const;

    std::vector<std::string> varied_;
    std::vector<std::size_t> counts_;
    std::size_t points_ = 0;
    std::map<ControllerKind, std::vector<Cell>> cells_;
    std::vector<std::vector<double>> values_;  ///< per axis, the values seen at each index
};

}  // namespace sa::ui
