#pragma once
/// @file Sampler.h
/// Repeated, warmed-up timing of a batch of calls, summarised by median and spread.

#include <chrono>
#include <vector>

namespace sa::bench {

/// Median and the 10th and 90th percentiles of the samples (linear interpolation).
struct Spread {
    double median = 0.0;
    double p10 = 0.0;
    double p90 = 0.0;
    int samples = 0;
};

/// Summarises samples (any order); all zero when there are none.
Spread spread(std::vector<double> samples);

/// How many batches to time, and how many calls per batch.
struct Plan {
    int warmup = 3;  ///< untimed batches first (caches, branch predictors, lazy set-up)
    int reps = 15;   ///< timed batches
    long batch = 1;  ///< calls per batch
};

/// Both clocks over the same batches.
struct Timing {
    /// CPU time of the calling thread (CLOCK_THREAD_CPUTIME_ID): on a shared, loaded
    /// machine it leaves out the time the thread waited for a core.
    Spread cpu;
    Spread wall;  ///< steady_clock
};

/// Keeps the compiler from discarding the benchmarked work.
void keep(double v);
/// CPU time consumed by the calling thread, ns.
double threadCpuNs();
/// CPU time consumed by the whole process (every thread), ns.
double processCpuNs();

/// Runs setup() untimed, then `batch` calls of fn(i) timed, for every warm-up and timed
/// batch; each sample is the batch's time per call, in ns. fn returns a value that is
/// kept, so its work cannot be optimised away.
template <class Setup, class Fn>
Timing timeBatches(const Plan& plan, Setup&& setup, Fn&& fn) {
    std::vector<double> cpu, wall;
    cpu.reserve(static_cast<std::size_t>(plan.reps));
    wall.reserve(static_cast<std::size_t>(plan.reps));
    for (int rep = 0; rep < plan.warmup + plan.reps; ++rep) {
        setup();
        double sink = 0.0;
        const double c0 = threadCpuNs();
        const auto t0 = std::chrono::steady_clock::now();
        for (long i = 0; i < plan.batch; ++i) sink += fn(i);
        const auto t1 = std::chrono::steady_clock::now();
        const double c1 = threadCpuNs();
        keep(sink);
        if (rep < plan.warmup) continue;
        const auto n = static_cast<double>(plan.batch);
        cpu.push_back((c1 - c0) / n);
        wall.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / n);
    }
    return {spread(std::move(cpu)), spread(std::move(wall))};
}

}  // namespace sa::bench
