#include "plot/PlotSamples.h"

#include <algorithm>
#include <cmath>

namespace sa::ui {

const std::array<SampleValue, PlotSamples::kValues>& PlotSamples::values() {
    static constexpr std::array<SampleValue, kValues> kValueOf{
        [](const Sample& s) { return s.q[0]; },   [](const Sample& s) { return s.q[1]; },
        [](const Sample& s) { return s.qd[0]; },  [](const Sample& s) { return s.qd[1]; },
        [](const Sample& s) { return s.e[0]; },   [](const Sample& s) { return s.e[1]; },
        [](const Sample& s) { return s.tau[0]; }, [](const Sample& s) { return s.tau[1]; },
        [](const Sample& s) { return s.s[0]; },   [](const Sample& s) { return s.s[1]; }};
    return kValueOf;
}

PlotSamples::PlotSamples(double duration, int buckets)
    : scale_(duration > 0.0 ? buckets / duration : 0.0),
      buckets_(static_cast<std::size_t>(std::max(buckets, 1))) {}

void PlotSamples::add(const Sample& s) {
    ++added_;
    const double k = std::floor(s.t * scale_);
    const auto i = static_cast<std::size_t>(
        std::clamp(std::isfinite(k) ? k : 0.0, 0.0, static_cast<double>(buckets_.size() - 1)));
    Bucket& b = buckets_[i];
    if (!b.used) {
        b.used = true;
        b.first = s;
        b.lo.fill(s);
        b.hi.fill(s);
        return;
    }
    const auto& value = values();
    for (int v = 0; v < kValues; ++v) {
        const double x = value[v](s);
        if (x < value[v](b.lo[v])) b.lo[v] = s;
        if (x > value[v](b.hi[v])) b.hi[v] = s;
    }
}

std::vector<Sample> PlotSamples::samples() const {
    std::vector<Sample> out;
    for (const Bucket& b : buckets_) {
        if (!b.used) continue;
        const std::size_t start = out.size();
        out.push_back(b.first);
        out.insert(out.end(), b.lo.begin(), b.lo.end());
        out.insert(out.end(), b.hi.begin(), b.hi.end());
        // Within a bucket, in time order and each sample once (samples have distinct times).
        std::sort(out.begin() + static_cast<std::ptrdiff_t>(start), out.end(),
                  [](const Sample& a, const Sample& c) { return a.t < c.t; });
        out.erase(std::unique(out.begin() + static_cast<std::ptrdiff_t>(start), out.end(),
                              [](const Sample& a, const Sample& c) { return a.t == c.t; }),
                  out.end());
    }
    return out;
}

}  // namespace sa::ui
