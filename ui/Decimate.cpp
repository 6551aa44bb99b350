#include "Decimate.h"

#include <algorithm>
#include <cmath>

namespace sa::ui {

QList<QPointF> decimateMinMax(std::span<const Sample> samples, SampleValue value, double t0,
                              double t1, int columns) {
    QList<QPointF> out;
    columns = std::max(columns, 1);
    if (samples.size() <= static_cast<std::size_t>(2 * columns) || !(t1 > t0)) {
        out.reserve(static_cast<qsizetype>(samples.size()));
        for (const Sample& s : samples) out.append({s.t, value(s)});
        return out;
    }
    out.reserve(2 * columns);
    const double width = (t1 - t0) / columns;
    std::size_t i = 0;
    while (i < samples.size()) {
        const double bucket = std::floor((samples[i].t - t0) / width);
        std::size_t lo = i, hi = i;
        std::size_t j = i + 1;
        for (; j < samples.size() && std::floor((samples[j].t - t0) / width) == bucket; ++j) {
            if (value(samples[j]) < value(samples[lo])) lo = j;
            if (value(samples[j]) > value(samples[hi])) hi = j;
        }
        const std::size_t first = std::min(lo, hi), second = std::max(lo, hi);
        out.append({samples[first].t, value(samples[first])});
        if (second != first) out.append({samples[second].t, value(samples[second])});
        i = j;
    }
    return out;
}

QList<QPointF> decimateStride(std::span<const Sample> samples, SampleValue x, SampleValue y,
                              int maxPoints) {
    QList<QPointF> out;
    if (samples.empty()) return out;
    maxPoints = std::max(maxPoints, 2);
    const std::size_t stride = (samples.size() + maxPoints - 2) / (maxPoints - 1);
    out.reserve(maxPoints);
    for (std::size_t i = 0; i < samples.size(); i += std::max<std::size_t>(stride, 1))
        out.append({x(samples[i]), y(samples[i])});
    const Sample& last = samples.back();
    if (out.back() != QPointF(x(last), y(last))) out.append({x(last), y(last)});
    return out;
}

}  // namespace sa::ui
