#include "settings/NumberFormat.h"

#include <algorithm>
#include <cmath>

namespace sa::ui {

namespace {

// The power of ten of the default's leading digit, or of a hundredth of the range when
// the default is 0 (a torque limit of 0 in [0, 1e6] is shown in whole N·m).
int leadingDigit(const ParamInfo& info, double def) {
    double m = std::abs(def);
    if (m == 0.0) {
        const Range& r = info.range;
        const double span = std::isfinite(r.max - r.min) ? r.max - r.min : 100.0;
        m = span / 100.0;
    }
    return m > 0.0 ? int(std::floor(std::log10(m))) : 0;
}

}  // namespace

int decimalsFor(const ParamInfo& info, double def) {
    if (info.integer) return 0;
    return std::clamp(2 - leadingDigit(info, def), 0, 6);
}

Range shownRange(const ParamInfo& info, int decimals) {
    const Range& r = info.range;
    const double k = std::pow(10.0, decimals);
    Range out{.min = r.min, .max = r.max};
    if (std::isfinite(r.min)) {
        out.min = std::ceil(r.min * k) / k;
        if (r.minOpen && !(out.min > r.min)) out.min += 1.0 / k;
    }
    if (std::isfinite(r.max)) {
        out.max = std::floor(r.max * k) / k;
        if (r.maxOpen && !(out.max < r.max)) out.max -= 1.0 / k;
    }
    return out;
}

double stepFor(const ParamInfo& info, double def) {
    if (info.integer) return 1.0;
    return std::pow(10.0, -std::max(decimalsFor(info, def) - 1, 0));
}

}  // namespace sa::ui
