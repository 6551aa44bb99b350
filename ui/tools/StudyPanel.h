#pragma once
/// @file StudyPanel.h
/// Simulation > Study…: a finished `slidingarm study` opened in the window: the first lines
/// of its verdict, the ranking of its laws, the front of tracking against chattering, and
/// each law's tuned scenario added as a run with one click.

#include <QWidget>
#include <functional>
#include <memory>
#include <optional>

#include "tools/StudyFolder.h"

class QLabel;
class QTableWidget;
class QTextBrowser;
class QVBoxLayout;

namespace sa::ui {

class Plot;

class StudyPanel : public QWidget {
    Q_OBJECT
  public:
    /// What "Add as run" does with a law's tuned scenario file (DIR/tuned/NAME.json).
    using AddRun = std::function<void(const QString& tunedPath)>;

    explicit StudyPanel(AddRun addRun, QWidget* parent = nullptr);
    ~StudyPanel() override;

    /// Shows the finished study in dir; false, *error and the same message in the panel
    /// (naming the file) when dir is not one. The study shown before stays.
    bool openStudy(const QString& dir, QString* error = nullptr);
    /// "Open study…": a folder chooser, then openStudy.
    void chooseStudy();

    /// The study shown; nullopt before one opened.
    [[nodiscard]] const std::optional<StudyFolder>& study() const { return study_; }
    /// The front: one series per law (its front's points joined, in rising chattering).
    [[nodiscard]] Plot& front() const { return *plot_; }
    /// The ranking's rows, in their order: the laws by place, then median objective.
    [[nodiscard]] QTableWidget& ranking() const { return *ranking_; }
    /// The refusal shown, or empty.
    [[nodiscard]] QString message() const;

  private:
    void showStudy();
    void showRanking();
    void showFront();

    AddRun addRun_;
    std::optional<StudyFolder> study_;
    QLabel* title_ = nullptr;
    QLabel* message_ = nullptr;
    QTextBrowser* verdict_ = nullptr;
    QTableWidget* ranking_ = nullptr;
    QVBoxLayout* plotBox_ = nullptr;
    std::unique_ptr<Plot> plot_;
};

}  // namespace sa::ui
