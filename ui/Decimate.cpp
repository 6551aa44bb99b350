#include "Decimate.h"

#include <algorithm>
#include <cmath>

namespace sa::ui {

std::vector<QList<QPointF>> decimateMinMax(std::span<const Sample> samples,
                                           std::span<const SampleValue> values, double t0,
                                           double t1, int columns) {
    const std::size_t n = samples.size(), m = values.size();
    std::vector<QList<QPointF>> out(m);
    columns = std::max(columns, 1);
    if (n <= static_cast<std::size_t>(2 * columns) || !(t1 > t0)) {
        for (std::size_t k = 0; k < m; ++k) {
            out[k].reserve(static_cast<qsizetype>(n));
            for (const Sample& s : samples) out[k].append({s.t, values[k](s)});
        }
        return out;
    }
    for (QList<QPointF>& o : out) o.reserve(2 * (columns + 1));
    // One pass over the samples (184 B each) for every value: a 60 s window at
    // 1 kHz is 10 MB, read once per frame rather than once per curve.
    const double perSecond = columns / (t1 - t0);  // column k = floor(t * perSecond)
    std::vector<std::size_t> lo(m), hi(m);
    std::vector<double> vlo(m), vhi(m);
    std::size_t i = 0;
    while (i < n) {
        const double column = std::floor(samples[i].t * perSecond);
        for (std::size_t k = 0; k < m; ++k) {
            lo[k] = hi[k] = i;
            vlo[k] = vhi[k] = values[k](samples[i]);
        }
        std::size_t j = i + 1;
        for (; j < n && std::floor(samples[j].t * perSecond) == column; ++j)
            for (std::size_t k = 0; k < m; ++k) {
                const double v = values[k](samples[j]);
                if (v < vlo[k]) vlo[k] = v, lo[k] = j;
                if (v > vhi[k]) vhi[k] = v, hi[k] = j;
            }
        for (std::size_t k = 0; k < m; ++k) {
            const bool minFirst = lo[k] <= hi[k];
            const std::size_t a = minFirst ? lo[k] : hi[k], b = minFirst ? hi[k] : lo[k];
            out[k].append({samples[a].t, minFirst ? vlo[k] : vhi[k]});
            if (b != a) out[k].append({samples[b].t, minFirst ? vhi[k] : vlo[k]});
        }
        i = j;
    }
    return out;
}

QList<QPointF> decimateMinMax(std::span<const Sample> samples, SampleValue value, double t0,
                              double t1, int columns) {
    const SampleValue one[] = {value};
    return std::move(decimateMinMax(samples, one, t0, t1, columns).front());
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
