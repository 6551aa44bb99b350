#include "bench/Sampler.h"

#include <algorithm>
#include <cmath>
#include <ctime>

namespace sa::bench {

namespace {
// A volatile store per batch is enough to make the summed results observable.
volatile double gSink = 0.0;

double percentile(const std::vector<double>& sorted, double p) {
    const double pos = p * static_cast<double>(sorted.size() - 1);
    const auto lo = static_cast<std::size_t>(std::floor(pos));
    const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
    const double f = pos - static_cast<double>(lo);
    return sorted[lo] + f * (sorted[hi] - sorted[lo]);
}
}  // namespace

void keep(double v) {
    gSink = gSink + v;
}

namespace {
double clockNs(clockid_t id) {
    timespec ts{};
    clock_gettime(id, &ts);
    return static_cast<double>(ts.tv_sec) * 1e9 + static_cast<double>(ts.tv_nsec);
}
}  // namespace

double threadCpuNs() {
    return clockNs(CLOCK_THREAD_CPUTIME_ID);
}

double processCpuNs() {
    return clockNs(CLOCK_PROCESS_CPUTIME_ID);
}

Spread spread(std::vector<double> samples) {
    Spread s;
    if (samples.empty()) return s;
    std::sort(samples.begin(), samples.end());
    s.median = percentile(samples, 0.5);
    s.p10 = percentile(samples, 0.1);
    s.p90 = percentile(samples, 0.9);
    s.samples = static_cast<int>(samples.size());
    return s;
}

}  // namespace sa::bench
