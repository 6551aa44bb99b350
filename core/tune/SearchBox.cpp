#include "tune/SearchBox.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sa {

namespace {

constexpr double kDecadesEitherSide = 3.0;
constexpr double kOpenEnd = 1e-9;

}  // namespace

double TunedGain::at(double u) const {
    u = std::clamp(u, 0.0, 1.0);
    // Clamped: pow and the sum may round a hair past an end of the range.
    return std::clamp(logarithmic ? lo * std::pow(hi / lo, u) : lo + u * (hi - lo), lo, hi);
}

double TunedGain::unitOf(double x) const {
    x = std::clamp(x, lo, hi);
    if (logarithmic) return std::log(x / lo) / std::log(hi / lo);
    return (x - lo) / (hi - lo);
}

std::vector<TunedGain> searchBox(ControllerKind k) {
    std::vector<TunedGain> box;
    const Scenario defaults{};
    for (const ControlGain& gain : controllerEntry(k).tunableGains()) {
        auto field = scenarioField(gain);
        if (!field)
            throw std::logic_error("the registry lists a gain of " +
                                   std::string(controllerEntry(k).name) +
                                   " that is no scenario field");
        const Range& r = field->info.range;
        TunedGain g{.field = *field};
        const bool narrow = r.min > 0.0 && r.max < 100.0 * r.min;
        if (narrow || (r.min == 0.0 && r.max <= 1.0)) {
            const double span = r.max - r.min;
            g.lo = r.minOpen ? r.min + kOpenEnd * span : r.min;
            g.hi = r.maxOpen ? r.max - kOpenEnd * span : r.max;
        } else {
            const double hand = field->get(defaults);
            const double factor = std::pow(10.0, kDecadesEitherSide);
            g.logarithmic = true;
            g.lo = std::max(hand / factor, r.minOpen ? r.min * (1 + kOpenEnd) : r.min);
            g.hi = std::min(hand * factor, r.maxOpen ? r.max * (1 - kOpenEnd) : r.max);
        }
        box.push_back(std::move(g));
    }
    return box;
}

void applyGains(Scenario& s, const std::vector<TunedGain>& box, const std::vector<double>& gains) {
    for (std::size_t i = 0; i < box.size() && i < gains.size(); ++i) box[i].field.set(s, gains[i]);
}

}  // namespace sa
