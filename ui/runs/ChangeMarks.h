#pragma once
/// @file ChangeMarks.h
/// The moments a run's settings changed while it ran: the charts mark each one, with
/// what changed on hover.

#include <QString>
#include <vector>

#include "sim/Scenario.h"

namespace sa::ui {

/// One change of a run's settings that acted on its law.
struct ChangeMark {
    double t = 0.0;     ///< the run's sim time when it took the change, s
    QString what;       ///< "k01 = 10, switching = sign" (describeChange)
    Scenario before;    ///< the settings it ran with until t
    double last = 0.0;  ///< the latest change joined into it, s (t if none)
};

/// A run's marks since its last reset, and the settings it steps with now.
class ChangeMarks {
  public:
    /// Changes closer than this in sim time to the one before are one mark: a slider
    /// dragged while the run goes on, however long the drag, is one change, from where it
    /// started to where it stopped.
    static constexpr double kJoinSeconds = 0.5;
    /// Marks kept per run; the oldest go first.
    static constexpr std::size_t kMaxMarks = 500;

    /// The run (re)started with these settings: no marks.
    void restart(const Scenario& applied);
    /// The run reported these settings at sim time t (RunBatch::applied, with the fields
    /// that wait for a reset still in it). A change that acts now adds a mark at t, or
    /// joins the last mark when its latest change is less than kJoinSeconds before t; a joined mark
    /// that comes back to where it started goes.
    void take(double t, const Scenario& applied);

    [[nodiscard]] const std::vector<ChangeMark>& marks() const { return marks_; }
    /// The settings acting now: the applied ones less what waits for the next reset.
    [[nodiscard]] const Scenario& live() const { return live_; }

  private:
    Scenario live_;
    std::vector<ChangeMark> marks_;
};

}  // namespace sa::ui
