#pragma once
/// @file TunePanel.h
/// Simulation > Tune the selected run: the tuner of `slidingarm tune` on the run's scenario,
/// in the background, with its convergence drawn live, Cancel, and Apply, which adds the
/// tuned gains as a run beside the old one.

#include <QWidget>
#include <memory>
#include <optional>

#include "sim/Scenario.h"

class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;
class QDoubleSpinBox;

namespace sa::ui {

class BackgroundJob;
class Plot;

class TunePanel : public QWidget {
    Q_OBJECT
  public:
    explicit TunePanel(QWidget* parent = nullptr);
    ~TunePanel() override;

    /// The run Start tunes: its scenario (law, gains, plant, everything) and its name.
    void setRun(const Scenario& s, const QString& name);
    /// Reads the fields and starts the search in the background; false and *error naming
    /// the field when one is wrong (the message also shows under that field).
    bool start(QString* error = nullptr);
    /// Stops the search at its next point; what was evaluated is kept and can be applied.
    void cancel();
    [[nodiscard]] bool running() const;
    /// The run's scenario with the best gains found (on the run's own plant and duration);
    /// nullopt before a search has evaluated a point.
    [[nodiscard]] std::optional<Scenario> tuned() const { return tuned_; }
    /// Evaluations done of the search running or last run.
    [[nodiscard]] std::size_t evaluationsDone() const { return done_; }
    [[nodiscard]] Plot& convergence() const { return *plot_; }
    [[nodiscard]] QString status() const;

  signals:
    /// Apply: the tuned scenario, to add as a run, named name.
    void applyRequested(const Scenario& s, const QString& name);
    /// The search ended (all its evaluations, or cancelled).
    void finished();

  private:
    struct Search;
    /// The search's convergence and status so far; its result once it has ended.
    void showSearch();
    void showField(QLabel* label, const QString& message);

    Scenario run_;
    QString runName_;
    std::optional<Scenario> tuned_;
    std::size_t done_ = 0;
    BackgroundJob* job_;
    std::shared_ptr<Search> search_;  ///< what the search running fills

    QLabel* title_ = nullptr;
    QComboBox* objective_ = nullptr;
    QLineEdit* budget_ = nullptr;
    QLabel* budgetError_ = nullptr;
    QLineEdit* training_ = nullptr;
    QLabel* trainingWords_ = nullptr;  // the set in the parameter tables' words
    QLabel* trainingError_ = nullptr;
    QComboBox* plant_ = nullptr;
    QDoubleSpinBox* duration_ = nullptr;
    QSpinBox* evaluations_ = nullptr;
    QSpinBox* seed_ = nullptr;
    QPushButton* start_ = nullptr;
    QPushButton* cancel_ = nullptr;
    QPushButton* apply_ = nullptr;
    QLabel* status_ = nullptr;
    std::unique_ptr<Plot> plot_;
};

}  // namespace sa::ui
