#include "worker/CatchUpWatch.h"

#include <ctime>

namespace sa::ui {

namespace {
double threadCpuSeconds() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}
}  // namespace

std::vector<CatchUpWatch::CaughtUp> CatchUpWatch::look(const RunSet& runs) {
    std::vector<CaughtUp> done;
    const auto now = std::chrono::steady_clock::now();
    const double cpu = threadCpuSeconds();
    for (auto it = started_.begin(); it != started_.end();) {
        const Run* r = runs.find(it->first);
        if (r && runs.lagging(*r)) {
            ++it;
            continue;
        }
        if (r)
            done.push_back(
                {r->id, std::chrono::duration<double, std::milli>(now - it->second.wall).count(),
                 (cpu - it->second.cpuSeconds) * 1e3});
        it = started_.erase(it);
    }
    for (const Run& r : runs.runs())
        if (!r.held && runs.lagging(r)) started_.try_emplace(r.id, Start{now, cpu});
    return done;
}

}  // namespace sa::ui
