#include "bench/Machine.h"

#include <fstream>
#include <thread>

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

}  // namespace sa::bench
