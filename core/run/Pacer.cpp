#include "run/Pacer.h"

#include <cmath>

namespace sa {

void Pacer::anchor(double wall, double sim, double speed) {
    wall0_ = wall;
    sim0_ = sim;
    speed_ = speed;
    anchored_ = true;
}

long Pacer::due(double wall, double sim, double dt, double speed) {
    if (speed == kAsFastAsPossible) {
        anchored_ = false;
        return kUnbounded;
    }
    if (!anchored_ || speed != speed_) anchor(wall, sim, speed);
    const double target = sim0_ + speed * (wall - wall0_);
    // A step is due once wall time × speed has reached its end, so sim time never
    // runs ahead of wall time. Behind by a whole period is the normal state just
    // before a step (at 1 Hz for nearly a second); only what lies beyond that
    // counts towards a stall.
    const double behind = target - sim;
    if (behind - dt > speed * kStallSeconds) {
        ++stalls_;
        anchor(wall, sim, speed);  // drop the backlog: sim time follows wall time from here
        return 0;
    }
    // The relative slack absorbs rounding in sim = steps × dt.
    const double n = std::floor(behind / dt + 1e-9);
    return n > 0.0 ? static_cast<long>(n) : 0;
}

}  // namespace sa
