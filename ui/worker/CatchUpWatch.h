#pragma once
/// @file CatchUpWatch.h
/// How long each late run of the worker took to catch up, in wall and CPU time.

#include <chrono>
#include <map>
#include <vector>

#include "run/RunSet.h"

namespace sa::ui {

/// Times each run from the first look that finds it catching up (behind the clock, not
/// held) to the first that finds it in the lockstep: the wall time, and the CPU time of
/// the calling thread (the worker's: what catching up cost it, whatever the load).
/// Worker-thread state only.
class CatchUpWatch {
  public:
    struct CaughtUp {
        int id = 0;
        double wallMs = 0.0, cpuMs = 0.0;
    };
    /// Starts the clocks of runs that began catching up and returns the runs that caught
    /// up since the last look; forgets runs no longer in the set.
    std::vector<CaughtUp> look(const RunSet& runs);

  private:
    struct Start {
        std::chrono::steady_clock::time_point wall;
        double cpuSeconds = 0.0;
    };
    std::map<int, Start> started_;  // by run id
};

}  // namespace sa::ui
