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
    if ((target - sim) / speed > kStallSeconds) {
        ++stalls_;
        anchor(wall, sim, speed);  // drop the backlog: sim time follows wall time from here
        return 0;
    }
    // Steps whose sim time, rounded to the nearest period, has come.
    if (sim + 0.5 * dt > target) return 0;
    return static_cast<long>(std::floor((target - sim) / dt - 0.5)) + 1;
}

}  // namespace sa
