#pragma once
/// @file ParallelRunner.h
/// Many independent runs on every core: `compare`, `bench` and the sweeps share it.

#include <cstddef>
#include <functional>
#include <span>
#include <vector>

#include "run/Runner.h"

namespace sa {

/// The number of threads `jobs` asks for: 0 means one per core; never more than n, never 0.
[[nodiscard]] std::size_t threadCount(std::size_t jobs, std::size_t n);

/// Calls task(i) for every i in [0, n) on threadCount(jobs, n) threads, handing the
/// indices out in order as threads become free. A task must touch only its own data,
/// so the results do not depend on the schedule. The first exception a task throws is
/// rethrown here once every thread has finished.
void forEachParallel(std::size_t n, std::size_t jobs, const std::function<void(std::size_t)>& task);

/// Runs every scenario to its end, or until `stop` is requested, or each until its efforts
/// break one of `limits` (metrics only, no samples kept), in parallel.
[[nodiscard]] std::vector<RunResult> runAll(std::span<const Scenario> scenarios,
                                            std::size_t jobs = 0,
                                            const StopToken& stop = StopToken::none(),
                                            const RunLimits& limits = RunLimits::none());

}  // namespace sa
