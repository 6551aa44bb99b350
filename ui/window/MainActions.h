#pragma once
/// @file MainActions.h
/// The window's menus and toolbar, their keys, and what the file actions do.

#include <QObject>

#include "window/WindowMenus.h"

class QAction;
class QComboBox;
class QDoubleSpinBox;
class QMenu;

namespace sa::ui {

class FigureActions;

/// Builds the File, Simulation, View (Presentation) and Help menus and the simulation toolbar into
/// a MainWindow, and acts on them through the window's public interface. Space (run/pause), Ctrl+.
/// (step) and Ctrl+R (reset) work whatever has focus in the window, a number field included; Esc
/// leaves a field.
class MainActions : public QObject, public WindowMenus {
    Q_OBJECT
  public:
    explicit MainActions(MainWindow& w);
    ~MainActions() override;
    MainActions(const MainActions&) = delete;
    MainActions& operator=(const MainActions&) = delete;

    void showRunning(bool on) override;
    [[nodiscard]] bool showsRunning() const override;
    void showRunnable(bool on) override;
    void showSpeed(double factor) override;
    void showTimeWindow(double seconds) override;
    [[nodiscard]] Presentation& presentation() const override { return *presentation_; }
    /// Export charts and Record clip (File menu).
    [[nodiscard]] FigureActions& figures() const { return *figures_; }

  protected:
    bool eventFilter(QObject* watched, QEvent* e) override;

  private:
    void buildMenus();
    void buildToolbar();
    void openScenario();
    void saveScenarioAs();
    void exportCsv();
    void exportAllCsv();
    void about();

    MainWindow& w_;
    Presentation* presentation_ = nullptr;
    FigureActions* figures_ = nullptr;
    QMenu* help_ = nullptr;
    QAction* run_ = nullptr;
    bool running_ = false;  // as shown: the run action says Pause
    QAction* step_ = nullptr;
    QAction* reset_ = nullptr;
    QComboBox* speedBox_ = nullptr;
    QDoubleSpinBox* windowBox_ = nullptr;
};

}  // namespace sa::ui
