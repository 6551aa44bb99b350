#include "plot/DecimationCache.h"

#include <algorithm>
#include <cmath>

namespace sa::ui {

DecimationCache::DecimationCache(std::span<const SampleValue> values)
    : values_(values.begin(), values.end()) {}

void DecimationCache::forget() {
    closed_.clear();
    open_ = 0;
}

std::vector<QList<QPointF>> DecimationCache::decimate(std::span<const Sample> history,
                                                      std::uint64_t generation, double t0,
                                                      double t1, int columns) {
    const std::size_t m = values_.size();
    const auto from = std::lower_bound(history.begin(), history.end(), t0,
                                       [](const Sample& s, double t) { return s.t < t; });
    const auto i0 = static_cast<std::size_t>(from - history.begin());
    const std::size_t n = history.size() - i0;
    columns = std::max(columns, 1);
    // Few samples, or no columns to split the window into: every one, as decimateMinMax.
    if (n <= static_cast<std::size_t>(2 * columns) || !(t1 > t0)) {
        scanned_ = n;
        return decimateMinMax(history.subspan(i0), values_, t0, t1, columns);
    }
    const double perSecond = columns / (t1 - t0);
    if (generation != generation_ || perSecond != perSecond_ || open_ > history.size()) {
        forget();
        generation_ = generation;
        perSecond_ = perSecond;
    }
    std::vector<QList<QPointF>> out(m);
    for (QList<QPointF>& o : out) o.reserve(2 * (columns + 1));
    std::vector<ColumnPoints> column(m);
    auto put = [&](const std::vector<ColumnPoints>& c) {
        for (std::size_t k = 0; k < m; ++k)
            for (int p = 0; p < c[k].n; ++p) out[k].append(c[k].p[p]);
    };
    // The window's first column, cut at t0: read again every frame.
    const std::size_t cut = minMaxColumn(history, i0, perSecond, values_, column);
    put(column);
    scanned_ = cut - i0;
    // Closed columns before the window's second are no longer shown; the rest are kept
    // only if they follow the cut column without a gap (a window moved back has one).
    while (!closed_.empty() && closed_.front().first < cut) closed_.pop_front();
    if (closed_.empty() ? open_ != cut : closed_.front().first != cut) {
        forget();
        open_ = cut;
    }
    for (const Column& c : closed_) put(c.points);
    // From the first open column on: each column a later sample follows is closed now.
    for (std::size_t i = open_; i < history.size();) {
        const std::size_t next = minMaxColumn(history, i, perSecond, values_, column);
        scanned_ += next - i;
        put(column);
        if (next < history.size()) {
            closed_.push_back({i, column});
            open_ = next;
        }
        i = next;
    }
    return out;
}

}  // namespace sa::ui
