#pragma once
/// @file PaceMeter.h
/// The status bar's real-time factor: sim time per wall time over the last second of
/// batches while running. Paused it says so; a clock that went back (a reset, runs
/// replaced from t = 0) or a pause starts the measure again, so the figure is never
/// negative nor an average over the time it stood still.

#include <QString>
#include <deque>
#include <utility>

namespace sa::ui {

class PaceMeter {
  public:
    /// A batch taken at wall time `wall` (s) whose clock reads `sim` (s).
    void take(double wall, double sim);
    /// Forgets the measure (paused, run again, reset).
    void clear() { points_.clear(); }
    /// "1.00× real time" while running and measured, "— real time" before a figure,
    /// "paused" when not running.
    [[nodiscard]] QString text(bool running) const;

    /// The span measured over, s of wall time.
    static constexpr double kSpan = 1.0;

  private:
    std::deque<std::pair<double, double>> points_;  // (wall, sim)
};

}  // namespace sa::ui
