#include "bench/Machine.h"

#include <cstring>
#include <fstream>
#include <thread>

#ifdef __linux__
#include <sched.h>
#endif

namespace sa::bench {

std::array<double, 3> loadAverage() {
    std::array<double, 3> l{};
    std::ifstream f("/proc/loadavg");
    f >> l[0] >> l[1] >> l[2];
    return f ? l : std::array<double, 3>{};
}

Machine describeMachine() {
    Machine m;
    m.cpu = "unknown";
    std::ifstream f("/proc/cpuinfo");
    for (std::string line; std::getline(f, line);) {
        if (line.rfind("model name", 0) == 0) {
            const auto colon = line.find(':');
            if (colon != std::string::npos && colon + 2 <= line.size())
                m.cpu = line.substr(colon + 2);
            break;
        }
    }
    m.cores = static_cast<int>(std::thread::hardware_concurrency());
    m.loadBefore = loadAverage();
    return m;
}

#ifdef __linux__
CpuPin::CpuPin(int cpu) {
    static_assert(sizeof(cpu_set_t) <= sizeof old_, "old_ holds a cpu_set_t");
    cpu_set_t old;
    if (sched_getaffinity(0, sizeof old, &old) != 0) return;
    std::memcpy(old_, &old, sizeof old);
    const int target = cpu >= 0 ? cpu : sched_getcpu();
    if (target < 0 || target >= CPU_SETSIZE) return;
    cpu_set_t one;
    CPU_ZERO(&one);
    CPU_SET(target, &one);
    if (sched_setaffinity(0, sizeof one, &one) == 0) cpu_ = target;
}

CpuPin::~CpuPin() {
    if (cpu_ < 0) return;
    cpu_set_t old;
    std::memcpy(&old, old_, sizeof old);
    sched_setaffinity(0, sizeof old, &old);
}
#else
CpuPin::CpuPin(int) {}
CpuPin::~CpuPin() = default;
#endif

}  // namespace sa::bench
