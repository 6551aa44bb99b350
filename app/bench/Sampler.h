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

/// Keeps the compiler from discarding the benchmarked work.
void keep(double v);

/// Runs setup() untimed, then `batch` calls of fn(i) timed, for every warm-up and timed
/// batch; each sample is the batch's wall time per call, in ns. fn returns a value that
/// is kept, so its work cannot be optimised away.
template <class Setup, class Fn>
Spread timeBatches(const Plan& plan, Setup&& setup, Fn&& fn) {
    std::vector<double> ns;
    ns.reserve(static_cast<std::size_t>(plan.reps));
    for (int rep = 0; rep < plan.warmup + plan.reps; ++rep) {
        setup();
        double sink = 0.0;
        const auto t0 = std::chrono::steady_clock::now();
        for (long i = 0; i < plan.batch; ++i) sink += fn(i);
        const auto t1 = std::chrono::steady_clock::now();
        keep(sink);
        if (rep >= plan.warmup)
            ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() /
                         static_cast<double>(plan.batch));
    }
    return spread(std::move(ns));
}

}  // namespace sa::bench
