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
};

/// CPU model and core count; the load averages now (into loadBefore).
Machine describeMachine();
/// The 1, 5 and 15 minute load averages, zeros when /proc/loadavg is unreadable.
std::array<double, 3> loadAverage();

}  // namespace sa::bench
