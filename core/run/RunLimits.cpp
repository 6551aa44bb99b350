#include "run/RunLimits.h"

namespace sa {

const RunLimits& RunLimits::none() noexcept {
    static const RunLimits kNone;
    return kNone;
}

LimitWatch::LimitWatch(const RunLimits& limits, long totalSteps, double dt) : limits_(limits) {
    // The sum Metrics makes of the periods, in the same order: the chattering's bound then
    // divides by exactly the duration the whole run's figure divides by, so it is never above it.
    for (long i = 0; i < totalSteps; ++i) duration_ += dt;
}

std::array<EffortBounds, 2> LimitWatch::bounds(const Metrics& m) const {
    std::array<EffortBounds, 2> out{};
    for (std::size_t j = 0; j < 2; ++j) {
        out[j].chattering = duration_ > 0.0 ? m.torqueVariation()[j] / duration_ : 0.0;
        out[j].maxTorque = m.maxTorque()[j];
        out[j].torqueEnergy = m.torqueEnergy()[j];
    }
    return out;
}

std::optional<LimitBreak> LimitWatch::check(const Metrics& m, double time) const {
    const std::array<EffortBounds, 2> b = bounds(m);
    const struct {
        std::string_view name;
        const std::optional<double>& limit;
        double EffortBounds::*value;
    } efforts[] = {{"chattering", limits_.chattering, &EffortBounds::chattering},
                   {"maxTorque", limits_.maxTorque, &EffortBounds::maxTorque},
                   {"torqueEnergy", limits_.torqueEnergy, &EffortBounds::torqueEnergy}};
    for (const auto& e : efforts) {
        if (!e.limit) continue;
        for (int j = 0; j < 2; ++j) {
            const double v = b[static_cast<std::size_t>(j)].*e.value;
            if (v > *e.limit)
                return LimitBreak{.metric = e.name,
                                  .joint = j,
                                  .time = time,
                                  .limit = *e.limit,
                                  .lowerBound = v,
                                  .bounds = b};
        }
    }
    return std::nullopt;
}

}  // namespace sa
