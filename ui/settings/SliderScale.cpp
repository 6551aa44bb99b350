#include "settings/SliderScale.h"

#include <algorithm>
#include <cmath>

#include "settings/NumberFormat.h"

namespace sa::ui {

namespace {

// A span this many times the default's distance from its lower end would leave the default
// within a few percent of that end on a linear scale.
constexpr double kDecades = 20.0;

}  // namespace

SliderScale SliderScale::forField(const ParamInfo& info, double def, int steps, int decimals) {
    SliderScale s;
    s.integer_ = info.integer;
    const Range& rg = info.range;
    // An unbounded end becomes a practical span around the default; the spin box still
    // takes the whole range.
    const double size = std::max(10.0, 10.0 * std::abs(def));
    double lo = std::isfinite(rg.min) ? rg.min : std::min(-size, def - size);
    double hi = std::isfinite(rg.max) ? rg.max : std::max(lo + size, def + size);
    if (decimals >= 0) {
        const Range shown = shownRange(info, decimals);
        lo = std::max(lo, shown.min);
        hi = std::min(hi, shown.max);
    }
    if (info.integer) {
        s.steps_ = std::max(1, int(std::min(hi - lo, double(steps))));
        s.lo_ = lo;
        s.hi_ = hi;
        return s;
    }
    s.steps_ = std::max(1, steps);
    const double above = def - lo;
    if (lo >= 0.0 && above > 0.0 && (hi - lo) > kDecades * above) {
        // Logarithmic: an offset a tenth of the default's distance puts the default a good
        // way in from the lower end, which the slider still reaches exactly (0 for a gain).
        // An open lower end is refused itself: the slider stops a hundredth of the way to
        // the default, two decades below it.
        if (rg.minOpen) lo += above / 100.0;
        s.offset_ = (def - lo) / 10.0;
    } else if (decimals < 0 && (rg.minOpen || rg.maxOpen)) {
        // A linear scale stops one step short of an open end.
        const double step = (hi - lo) / s.steps_;
        if (rg.minOpen) lo += step;
        if (rg.maxOpen) hi -= step;
    }
    s.lo_ = lo;
    s.hi_ = hi;
    return s;
}

double SliderScale::valueAt(int pos) const {
    const double u = double(std::clamp(pos, 0, steps_)) / steps_;
    double v = 0.0;
    if (pos <= 0) {
        v = lo_;
    } else if (pos >= steps_) {
        v = hi_;
    } else if (logarithmic()) {
        v = lo_ - offset_ + offset_ * std::pow((hi_ - lo_ + offset_) / offset_, u);
    } else {
        v = lo_ + (hi_ - lo_) * u;
    }
    v = std::clamp(v, lo_, hi_);
    return integer_ ? std::round(v) : v;
}

int SliderScale::positionOf(double v) const {
    if (!(v > lo_)) return 0;  // also NaN
    if (!(v < hi_)) return steps_;
    double u = 0.0;
    if (logarithmic())
        u = std::log((v - lo_ + offset_) / offset_) / std::log((hi_ - lo_ + offset_) / offset_);
    else
        u = (v - lo_) / (hi_ - lo_);
    return std::clamp(int(std::lround(u * steps_)), 0, steps_);
}

}  // namespace sa::ui
