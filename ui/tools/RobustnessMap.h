#pragma once
/// @file RobustnessMap.h
/// The window's Robustness map: a sweep's heat map per controller and metric, from a
/// finished `slidingarm sweep` folder or from a small sweep of the current scenario run
/// in the background (progress, cancel). Hovering a cell shows its values; clicking
/// one hands its scenario to the window, to add as a run.

#include <QByteArray>
#include <QWidget>

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "plot/SweepFigures.h"
#include "run/Sweep.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSpinBox;
class QProgressBar;
class QPushButton;

namespace sa::ui {

class BackgroundJob;
class HeatMapView;

class RobustnessMap : public QWidget {
    Q_OBJECT
  public:
    explicit RobustnessMap(QWidget* parent = nullptr);
    ~RobustnessMap() override;

    /// Shows DIR's sweep.csv over the base scenario of its sweep.json; false with *error
    /// when they cannot be read or the sweep is not a 2-D grid.
    bool openDirectory(const QString& dir, QString* error);
    /// Shows sweep.csv bytes of a grid plan (the plan's base and axes).
    bool showSweep(const QByteArray& csv, const Scenario& base, std::vector<SweepAxis> grid,
                   QString* error);
    /// Runs every controller over a two-axis grid of base in the background; the map
    /// follows when it ends. Refuses (false, *error naming the field) a bad axis.
    bool startSweep(const Scenario& base, const std::vector<SweepAxis>& grid, QString* error);
    void cancelSweep();
    [[nodiscard]] bool sweeping() const;
    /// The sweep.csv of the folder shown ("" before any, and for a sweep run in the
    /// window, whose runs are shown from memory).
    [[nodiscard]] const QByteArray& csv() const { return csv_; }
    [[nodiscard]] HeatMapView& view() { return *view_; }
    /// The scenario of a cell of the map shown: the base with the cell's values and the
    /// chosen controller.
    [[nodiscard]] std::optional<Scenario> scenarioOfCell(std::size_t cell) const;
    /// A run's name for a cell, its axes in the tables' symbols and units: "smc, Δ = 20 %, A = 2".
    [[nodiscard]] QString nameOfCell(std::size_t cell) const;
    void setSelection(ControllerKind k, std::size_t metric);
    /// The scenario the Sweep button sweeps (the window's selected run).
    std::function<Scenario()> currentScenario;
    /// The grid the Sweep button asks for, as set in its two axis rows.
    [[nodiscard]] std::vector<SweepAxis> requestedGrid(QString* error) const;

  signals:
    /// A clicked cell of the map shown: scenarioOfCell and nameOfCell say what it holds.
    void runChosen(int cell);
    void sweepFinished();

  private:
    struct Swept;
    void redraw();
    void sweepEnded();
    /// False with *error unless the grid has two axes of more than one value.
    static bool drawable(const std::vector<SweepAxis>& grid, QString* error);
    /// Shows figures of a sweep of base over grid, with the controllers in `seen`.
    void showFigures(std::unique_ptr<SweepFigures> figures, const std::vector<ControllerKind>& seen,
                     const Scenario& base, std::vector<SweepAxis> grid);

    struct AxisRow {
        QComboBox* field;
        QDoubleSpinBox* from;
        QDoubleSpinBox* to;
        QSpinBox* count;
    };
    QWidget* buildSetup();
    std::array<AxisRow, 2> axes_{};
    QComboBox* controller_;
    QComboBox* metric_;
    HeatMapView* view_;
    QLabel* status_;
    QProgressBar* progress_;
    QPushButton* cancel_;
    QByteArray csv_;
    Scenario base_;
    std::vector<SweepAxis> grid_;
    std::unique_ptr<SweepFigures> figures_;
    BackgroundJob* job_;
    std::shared_ptr<Swept> swept_;  ///< what the sweep running fills
};

}  // namespace sa::ui
