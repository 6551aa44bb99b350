#include "plot/NiceTicks.h"

#include <algorithm>
#include <cmath>

namespace sa::ui {

namespace {
// A relative slack for the floating-point ends of a range and of a step.
constexpr double kSlack = 1e-9;
}  // namespace

double niceStep(double x) {
    const double z = std::pow(10.0, std::floor(std::log10(x)));
    for (double m : {1.0, 2.0, 5.0})
        if (x <= m * z * (1 + kSlack)) return m * z;
    return 10.0 * z;
}

Ticks niceTicks(double lo, double hi, int maxTicks) {
    maxTicks = std::max(2, maxTicks);
    if (!(hi > lo)) hi = lo + 1.0;
    Ticks t;
    t.step = niceStep((hi - lo) / (maxTicks - 1));
    for (;;) {
        const double first = std::ceil(lo / t.step - kSlack);
        const double last = std::floor(hi / t.step + kSlack);
        if (last - first + 1 <= maxTicks) {
            for (double k = first; k <= last; ++k) t.values.push_back(k * t.step);
            return t;
        }
        t.step = niceStep(t.step * (1 + 1e3 * kSlack));  // the next coarser step
    }
}

namespace {
// The multiples of step in [lo, hi].
std::vector<double> multiples(double lo, double hi, double step) {
    std::vector<double> v;
    const double first = std::ceil(lo / step - kSlack), last = std::floor(hi / step + kSlack);
    for (double k = first; k <= last; ++k) v.push_back(k * step);
    return v;
}
}  // namespace

AxisTicks fitTicks(double lo, double hi, bool roundEnds,
                   const std::function<bool(const Ticks&)>& fits, int maxTicks) {
    if (!(hi > lo)) hi = lo + 1.0;
    AxisTicks a, previous;  // previous: the last with two ticks or more
    double step = niceStep((hi - lo) / std::max(1, maxTicks - 1));
    // Each round a coarser step; 40 rounds span 13 decades, far beyond any axis.
    for (int round = 0; round < 40; ++round, step = niceStep(step * (1 + 1e3 * kSlack))) {
        a.lo = lo, a.hi = hi;
        if (roundEnds) {
            const double half = step / 2;
            a.lo = std::floor(lo / half + kSlack) * half;
            a.hi = std::ceil(hi / half - kSlack) * half;
        }
        a.ticks = {step, multiples(a.lo, a.hi, step)};
        if (a.ticks.values.size() < 2) {
            if (!previous.ticks.values.empty() || !roundEnds)
                return previous.ticks.values.empty() ? a : previous;
            a.lo = std::floor(lo / step + kSlack) * step;
            a.hi = std::ceil(hi / step - kSlack) * step;
            if (!(a.hi > a.lo)) a.hi = a.lo + step;
            a.ticks.values = multiples(a.lo, a.hi, step);
            return a;
        }
        if (int(a.ticks.values.size()) <= maxTicks && fits(a.ticks)) return a;
        previous = a;
    }
    return a;
}

QString tickLabel(double v, double step) {
    if (std::abs(v) < step * 1e-6) return "0";
    const int stepExponent = int(std::floor(std::log10(step) + kSlack));
    if (step >= 1e-4 && std::abs(v) < 1e6)
        return QString::number(v, 'f', std::max(0, -stepExponent));
    const int digits = int(std::floor(std::log10(std::abs(v)) + kSlack)) - stepExponent + 1;
    return QString::number(v, 'g', std::max(1, digits));
}

}  // namespace sa::ui
