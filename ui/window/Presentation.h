#pragma once
/// @file Presentation.h
/// The View menu: presentation mode (F11: full screen, larger text, thicker lines,
/// the settings reduced to the running law's gains), the whole window's text size
/// (Ctrl+= larger, Ctrl+- smaller, Ctrl+0 normal) and every dock, toolbar and chart
/// shown or hidden.

#include <QObject>
#include <QString>
#include <functional>
#include <vector>

class QAction;
class QMainWindow;
class QMenu;

namespace sa::ui {

class ArmView;
class ChartPanel;
class ControlPanel;

/// What the View menu restyles: the window and three of its panels.
struct PresentedWindow {
    QMainWindow& window;
    ChartPanel& charts;
    ArmView& arm;
    ControlPanel& controls;
    int settingsWidth;                   ///< the settings dock's least width, px
    std::function<void()> keepOnScreen;  ///< the window back inside its screen (run queued)
};

class Presentation : public QObject {
    Q_OBJECT
  public:
    /// The text size's range and its step per Ctrl+= / Ctrl+-, as factors of the
    /// desktop's font.
    static constexpr double kMinTextScale = 0.6, kMaxTextScale = 3.0, kTextStep = 1.15;
    /// Presentation mode's text, as a factor on top of the text size.
    static constexpr double kPresentationScale = 1.5;
    /// Presentation mode's chart text is at least this (px), for the back row.
    static constexpr double kPresentationChartPixels = 20.0;
    /// Curves and arm in presentation mode, px and times the usual.
    static constexpr double kPresentationPen = 2.5, kPresentationArmLines = 1.8;

    /// Builds the View menu; the docks and the toolbar must exist.
    explicit Presentation(PresentedWindow w);

    [[nodiscard]] QMenu* menu() const { return menu_; }
    [[nodiscard]] bool presenting() const { return presenting_; }
    void setPresenting(bool on);
    /// Clamped to [kMinTextScale, kMaxTextScale]; 1 is the desktop's font. Above 1, a size
    /// whose window would not fit its screen steps back (queued) with a message.
    void setTextScale(double k);
    [[nodiscard]] double textScale() const { return scale_; }
    /// The charts' text as now set, px.
    [[nodiscard]] double chartTextPixels() const { return chartPixels_; }

  private:
    void apply();
    void showCharts();
    // The settings dock no narrower than its rows in presentation mode.
    void fitSettings();
    // A text size whose window would not fit its screen steps back (then says so).
    void fitScreen();
    void forgetRefusal();

    PresentedWindow w_;
    QMenu* menu_ = nullptr;
    QAction* present_ = nullptr;
    bool presenting_ = false;
    bool wasMaximized_ = false;
    double scale_ = 1.0;
    double chartPixels_ = 0.0;
    std::vector<QAction*> chartActions_;  // View → Charts, by ChartPanel::Chart
    QString crowdedSaid_;                 // the charts last said to have no room
    QString crowdedMessage_;              // and the message that said so
    QString refusedMessage_;              // why the text did not grow
};

}  // namespace sa::ui
