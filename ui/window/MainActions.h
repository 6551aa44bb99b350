#pragma once
/// @file MainActions.h
/// The window's menus and toolbar, their keys, and what the file actions do.

#include <QObject>
#include <array>

class QAction;
class QComboBox;
class QDoubleSpinBox;
class QMenu;

namespace sa::ui {

class FigureActions;
class MainWindow;
class Presentation;

/// Builds the File, Simulation, View (Presentation) and Help menus and the simulation toolbar into
/// a MainWindow, and acts on them through the window's public interface. Space (run/pause), Ctrl+.
/// (step) and Ctrl+R (reset) work whatever has focus in the window, a number field included; Esc
/// leaves a field.
class MainActions : public QObject {
    Q_OBJECT
  public:
    /// Speeds on offer; 0 is "as fast as possible".
    static constexpr std::array<double, 8> kSpeeds = {0.1, 0.25, 0.5, 1.0, 2.0, 5.0, 10.0, 0.0};
    [[nodiscard]] static bool offersSpeed(double factor);

    explicit MainActions(MainWindow& w);
    ~MainActions() override;
    MainActions(const MainActions&) = delete;
    MainActions& operator=(const MainActions&) = delete;

    // Keep the toolbar truthful when the state changes elsewhere (the command line,
    // the saved settings, the loop stopping by itself); none of them acts back.
    void showRunning(bool on);
    [[nodiscard]] bool showsRunning() const;
    /// Off once the run finished or diverged: Run and Step wait for a reset.
    void showRunnable(bool on);
    void showSpeed(double factor);
    void showTimeWindow(double seconds);
    /// The View menu.
    [[nodiscard]] Presentation& presentation() const { return *presentation_; }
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
    QAction* step_ = nullptr;
    QAction* reset_ = nullptr;
    QComboBox* speedBox_ = nullptr;
    QDoubleSpinBox* windowBox_ = nullptr;
};

}  // namespace sa::ui
