#pragma once
/// @file ControlPanel.h
/// Every parameter of a scenario as a slider with a spin box (or a box, or a
/// list), generated from the core's parameter tables: a new gain appears here
/// without a line of UI code.

#include <QString>
#include <QWidget>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sim/Scenario.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QSlider;
class QFormLayout;
class QVBoxLayout;

namespace sa::ui {

class ControlPanel : public QWidget {
    Q_OBJECT
  public:
    /// Slider positions per parameter.
    static constexpr int kSliderSteps = 1000;

    explicit ControlPanel(QWidget* parent = nullptr);

    /// Shows s in every editor; emits nothing.
    void setScenario(const Scenario& s);
    [[nodiscard]] const Scenario& scenario() const { return scenario_; }
    /// The settings that wait for a reset were applied: clears the note.
    void resetApplied();
    /// On: only the controller's section and the running law's gains show
    /// (presentation mode); off: every section that applies.
    void setGainsOnly(bool on);
    [[nodiscard]] bool gainsOnly() const { return gainsOnly_; }
    /// The message shown after a refused value, or "" when the last change was accepted.
    [[nodiscard]] QString refusal() const;

  signals:
    /// A validated change; the caller posts it to the simulation.
    void scenarioChanged(const sa::Scenario& s);

  private:
    struct NumberRow {
        std::string key;  // "section.name", also the editors' object names
        ParamInfo info;
        std::function<double(const Scenario&)> get;
        std::function<void(Scenario&, double)> set;
        QDoubleSpinBox* spin = nullptr;
        QSlider* slider = nullptr;
        QCheckBox* check = nullptr;
        double lo = 0.0, hi = 1.0;  // the slider's span
    };
    struct ChoiceRow {
        std::string key;
        bool needsReset = false;
        std::function<std::string_view(const Scenario&)> get;
        std::function<bool(Scenario&, std::string_view)> set;
        QComboBox* combo = nullptr;
    };

    /// The group box of one section of the scenario, and whether it holds the fuzzy
    /// model's parameters.
    struct SectionBox {
        std::string_view name;
        bool fuzzyModel = false;
        QGroupBox* box = nullptr;
    };

    template <class S>
    void addSection(S section);
    void buildNumber(NumberRow& row, QFormLayout* form);
    void edited(NumberRow& row, double v);
    void chosen(ChoiceRow& row, const QString& option);
    bool accept(const Scenario& candidate, bool needsReset, const std::string& key);
    void refresh();
    void showSectionsOf(ControllerKind k);

    Scenario scenario_;
    std::vector<std::unique_ptr<NumberRow>> numbers_;
    std::vector<std::unique_ptr<ChoiceRow>> choices_;
    std::vector<SectionBox> sections_;
    QLabel* message_ = nullptr;
    QLabel* resetNote_ = nullptr;
    QVBoxLayout* layout_ = nullptr;
    bool gainsOnly_ = false;
};

}  // namespace sa::ui
