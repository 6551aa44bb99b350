#pragma once
/// @file Benchmarks.h
/// The measurements of `slidingarm bench`: the physics floor, the full control
/// step on both plants, each controller and each type reducer alone, and a whole compare.
/// Qt-free: everything here runs on the core (and the command line's runner).

#include <string>
#include <vector>

#include "bench/Sampler.h"
#include "sim/Scenario.h"

namespace sa::bench {

/// One measured figure: ns per call (or s per run for the compare), by the thread's CPU
/// time (the process's, over all threads, for the compare) and by the wall clock.
struct Figure {
    std::string key;    ///< stable id, e.g. "step.bullet"
    std::string label;  ///< what was measured, in words
    std::string unit;   ///< "ns" or "s"
    Timing value;
};

/// Which groups to measure and how hard.
struct Options {
    bool quick = false;  ///< fewer and shorter batches (for a smoke run)
    /// Groups to run: "floor", "step" (or one plant: "step-bullet", "step-analytic"),
    /// "controllers", "reducers", "compare"; empty = all.
    std::vector<std::string> only;
    /// The CPU for the single-thread figures; −1: the one the bench starts on.
    int cpu = -1;
    [[nodiscard]] bool wants(const std::string& group) const;
};

/// Runs the chosen groups on scenario `s` (the paper's Table I case), appending figures.
/// Batch sizes are fixed, so the work (and its instruction count) is repeatable. Every
/// figure but the compare runs pinned to one CPU (CpuPin), whose number goes to *cpuUsed
/// (−1 if it could not be pinned); the compare runs on all of them. Throws
/// std::invalid_argument when o.cpu names a CPU this process may not run on.
std::vector<Figure> runBenchmarks(const Scenario& s, const Options& o, int* cpuUsed = nullptr);

/// The figure with this key, or nullptr.
const Figure* find(const std::vector<Figure>& figures, const std::string& key);

}  // namespace sa::bench
