#pragma once
/// @file ControlPanel.h
/// Every parameter of a scenario as a slider with a spin box (or a box, or a list),
/// generated from the core's parameter tables: a new gain appears here without a line of
/// UI code. The controller and the gains it reads come first, then the disturbance and the
/// uncertainty; the other sections start folded.

#include <QString>
#include <QWidget>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/Scenario.h"

class QColor;
class QLabel;
class QVBoxLayout;

namespace sa::ui {

class FieldRow;
class SectionBox;
class SimulationWorker;

class ControlPanel : public QWidget {
    Q_OBJECT
  public:
    /// A validated change goes to worker's queue, for the run edited (none: a panel alone).
    explicit ControlPanel(SimulationWorker* worker = nullptr, QWidget* parent = nullptr);
    ~ControlPanel() override;

    /// The run whose settings the panel edits, its name and colour shown above them; none
    /// before the worker's first batch (a change then goes to the first run).
    void setEditedRun(std::optional<int> id, const QString& name = {}, const QColor& colour = {});
    [[nodiscard]] std::optional<int> editedRun() const { return editedRun_; }
    /// The worker's generation of the last change posted (0 before any).
    [[nodiscard]] quint64 lastPosted() const { return posted_; }

    /// Shows s in every editor; emits nothing but fuzzyModelUsed when that changes.
    void setScenario(const Scenario& s);
    [[nodiscard]] const Scenario& scenario() const { return scenario_; }
    /// The settings that wait for a reset were applied: clears their notes.
    void resetApplied();
    /// On: only the controller's section and the running law's gains show
    /// (presentation mode); off: every section that applies.
    void setGainsOnly(bool on);
    [[nodiscard]] bool gainsOnly() const { return gainsOnly_; }
    /// The message shown after a refused value, or "" when the last change was accepted.
    [[nodiscard]] QString refusal() const;
    /// True while the selected law runs on the type-2 fuzzy nominal model.
    [[nodiscard]] bool usesFuzzyModel() const;
    /// Every field of the section `name` back to its default, validated as one change.
    void restoreSectionDefaults(std::string_view name);
    /// Every field back to its default, validated as one change.
    void restoreAllDefaults();

  signals:
    /// A validated change, already posted to the worker.
    void scenarioChanged(const sa::Scenario& s);
    /// The selected law now does (or no longer does) run on the fuzzy nominal model.
    void fuzzyModelUsed(bool used);

  protected:
    void changeEvent(QEvent* e) override;

  private:
    void fitSpinWidths();
    /// One field's editors and how they reach the scenario.
    struct Row {
        std::string key;  // "section.name"
        std::string_view section;
        bool needsReset = false;
        FieldRow* widget = nullptr;
        QWidget* label = nullptr;
        SectionBox* box = nullptr;
        std::function<void(const Scenario&)> display;
        std::function<bool(const Scenario&, const Scenario&)> differs;
        std::function<bool(const Scenario&)> applies;
    };
    struct Section {
        std::string_view name;
        ControlSections control;  // its bit of ControlParams, empty outside it
        bool fuzzyModel = false;
        SectionBox* box = nullptr;
        std::function<void(Scenario&)> restoreDefaults;
    };

    template <class S>
    void addSection(S section);
    /// Validates candidate; a refusal shows under origin's field (or box's section).
    /// checkValue, when given, checks the edited value itself before the scenario's rules.
    bool admits(const Scenario& candidate, Row* origin, SectionBox* box,
                const std::function<void()>& checkValue = {});
    /// admits(candidate), then makes it the scenario and emits scenarioChanged.
    bool accept(const Scenario& candidate, Row* origin, SectionBox* box);
    void refresh();
    void arrange();
    /// Posts the scenario to the edited run, then emits scenarioChanged.
    void post();

    SimulationWorker* worker_ = nullptr;
    std::optional<int> editedRun_;
    QLabel* edited_ = nullptr;  // "Settings of: ■ name"
    quint64 posted_ = 0;
    Scenario scenario_;
    std::vector<std::unique_ptr<Row>> rows_;
    bool gainsOnly_ = false;
    std::vector<Section> sections_;
    QString refusal_;
    QVBoxLayout* sectionsLayout_ = nullptr;
};

}  // namespace sa::ui
