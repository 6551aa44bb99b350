#pragma once
/// @file WindowMenus.h
/// What the window tells its menus and toolbar, and asks of them: MainWindow knows
/// MainActions by this face alone.

#include <algorithm>
#include <array>

namespace sa::ui {

class MainWindow;
class Presentation;

class WindowMenus {
  public:
    /// Speeds on offer; 0 is "as fast as possible".
    static constexpr std::array<double, 8> kSpeeds = {0.1, 0.25, 0.5, 1.0, 2.0, 5.0, 10.0, 0.0};
    [[nodiscard]] static bool offersSpeed(double factor) {
        return std::find(kSpeeds.begin(), kSpeeds.end(), factor) != kSpeeds.end();
    }

    virtual ~WindowMenus() = default;
    // Keep the toolbar truthful when the state changes elsewhere (the command line,
    // the saved settings, the loop stopping by itself); none of them acts back.
    virtual void showRunning(bool on) = 0;
    [[nodiscard]] virtual bool showsRunning() const = 0;
    /// Off once the run finished or diverged: Run and Step wait for a reset.
    virtual void showRunnable(bool on) = 0;
    virtual void showSpeed(double factor) = 0;
    virtual void showTimeWindow(double seconds) = 0;
    /// The View menu.
    [[nodiscard]] virtual Presentation& presentation() const = 0;
};

/// Builds the menus and the toolbar into w (MainActions), which owns them.
WindowMenus* addMenus(MainWindow& w);

}  // namespace sa::ui
