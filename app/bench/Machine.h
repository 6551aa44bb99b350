#pragma once
/// @file Machine.h
/// What the figures were measured on: CPU model, cores, load average.

#include <array>
#include <string>

namespace sa::bench {

/// The machine and its load when the benchmark started and ended.
struct Machine {
    std::string cpu;                     ///< "model name" of /proc/cpuinfo, or "unknown"
    int cores = 0;                       ///< std::thread::hardware_concurrency()
    std::array<double, 3> loadBefore{};  ///< 1, 5, 15 min load averages (/proc/loadavg)
    std::array<double, 3> loadAfter{};
    int pinnedCpu = -1;  ///< the CPU the single-thread figures ran on, -1 when not pinned
};

/// CPU model and core count; the load averages now (into loadBefore).
Machine describeMachine();
/// The 1, 5 and 15 minute load averages, zeros when /proc/loadavg is unreadable.
std::array<double, 3> loadAverage();

/// Keeps the calling thread on one CPU while it lives, and gives back the old affinity
/// after: a VM's CPUs can differ in speed (on the 2-core machine of docs/performance.md by
/// up to 1.4×, depending on what shares them), so every single-thread figure of one run
/// should come from the same one. cpu < 0 takes the CPU the thread is on. Linux only;
/// elsewhere, or when the kernel refuses, nothing is pinned and cpu() is −1.
class CpuPin {
  public:
    explicit CpuPin(int cpu = -1);
    ~CpuPin();
    CpuPin(const CpuPin&) = delete;
    CpuPin& operator=(const CpuPin&) = delete;
    [[nodiscard]] int cpu() const { return cpu_; }

  private:
    int cpu_ = -1;
    unsigned char old_[128] = {};  // the previous cpu_set_t (glibc's is 128 bytes)
};

}  // namespace sa::bench
