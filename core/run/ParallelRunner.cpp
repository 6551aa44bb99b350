#include "run/ParallelRunner.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

namespace sa {

std::size_t threadCount(std::size_t jobs, std::size_t n) {
    const std::size_t wanted = jobs != 0 ? jobs : std::thread::hardware_concurrency();
    return std::clamp<std::size_t>(wanted, 1, std::max<std::size_t>(n, 1));
}

void forEachParallel(std::size_t n, std::size_t jobs,
                     const std::function<void(std::size_t)>& task) {
    std::atomic<std::size_t> next{0};
    std::exception_ptr failure;
    std::mutex failureMutex;
    auto worker = [&] {
        for (std::size_t i = next++; i < n; i = next++) {
            try {
                task(i);
            } catch (...) {
                const std::lock_guard lock(failureMutex);
                if (!failure) failure = std::current_exception();
            }
        }
    };
    const std::size_t threads = threadCount(jobs, n);
    std::vector<std::thread> pool;
    pool.reserve(threads - 1);
    for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(worker);
    worker();  // the calling thread is one of them
    for (auto& t : pool) t.join();
    if (failure) std::rethrow_exception(failure);
}

std::vector<RunResult> runAll(std::span<const Scenario> scenarios, std::size_t jobs,
                              const StopToken& stop, const RunLimits& limits) {
    std::vector<RunResult> results(scenarios.size());
    forEachParallel(scenarios.size(), jobs,
                    [&](std::size_t i) { results[i] = simulate(scenarios[i], {}, stop, limits); });
    return results;
}

}  // namespace sa
