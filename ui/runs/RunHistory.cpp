#include "runs/RunHistory.h"

#include <algorithm>
#include <atomic>

namespace sa::ui {

void RunHistory::append(std::span<const Sample> batch) {
    if (batch.size() > cap_) batch = batch.last(cap_);
    if (samples_.size() + batch.size() > cap_) {
        // Dropping (at least) half at once keeps appends amortised O(1).
        const std::size_t keep = std::min({samples_.size(), cap_ / 2, cap_ - batch.size()});
        samples_.erase(samples_.begin(), samples_.end() - static_cast<std::ptrdiff_t>(keep));
        truncated_ = true;
        generation_ = nextGeneration();
    }
    samples_.insert(samples_.end(), batch.begin(), batch.end());
}

std::uint64_t RunHistory::nextGeneration() {
    static std::atomic<std::uint64_t> next{1};
    return next.fetch_add(1);
}

std::span<const Sample> RunHistory::since(double from) const {
    const auto it = std::lower_bound(samples_.begin(), samples_.end(), from,
                                     [](const Sample& s, double t) { return s.t < t; });
    return {it, samples_.end()};
}

}  // namespace sa::ui
