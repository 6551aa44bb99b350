#pragma once
/// @file Pacer.h
/// How many control steps a real-time loop takes now, so that sim time follows wall time.

#include <limits>

namespace sa {

/// Paces a fixed-step loop against a wall clock, as MuJoCo's simulate does: sim
/// time follows wall time × speed, and after a stall (a debugger, a busy machine)
/// the loop re-syncs instead of racing to catch up. It reads no clock: the caller
/// passes wall times (s, on any monotonic clock), so a test can drive it with a
/// fake one. Not thread-safe; one loop owns it.
class Pacer {
  public:
    /// Speed value meaning "as fast as possible".
    static constexpr double kAsFastAsPossible = 0.0;
    /// When the loop falls this far (wall s) behind beyond one control period, it
    /// re-syncs instead of catching up.
    static constexpr double kStallSeconds = 0.1;
    /// due() when every step is due at once (as fast as possible).
    static constexpr long kUnbounded = std::numeric_limits<long>::max();

    /// Forgets the pace: the next due() starts from its own wall and sim time
    /// (after a pause, a reset or a change of the control period).
    void restart() { anchored_ = false; }

    /// The control steps of period dt due at wall time `wall` when the loop is at
    /// sim time `sim`, at `speed` (sim s per wall s, or kAsFastAsPossible): those
    /// that end by wall time × speed, so sim time trails it by less than a period.
    /// A change of speed re-anchors; so does a stall, which then takes no step.
    [[nodiscard]] long due(double wall, double sim, double dt, double speed);

    /// How often due() re-synced after a stall since construction.
    [[nodiscard]] long stalls() const { return stalls_; }

  private:
    void anchor(double wall, double sim, double speed);

    bool anchored_ = false;
    double wall0_ = 0.0, sim0_ = 0.0, speed_ = 0.0;
    long stalls_ = 0;
};

}  // namespace sa
