#include "plot/Decimate.h"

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
    // One pass over the samples (248 B each) for every value: a 60 s window at
    // 1 kHz is 15 MB, read once per frame rather than once per curve.
    const double perSecond = columns / (t1 - t0);  // column k = floor(t * perSecond)
    std::vector<ColumnPoints> column(m);
    for (std::size_t i = 0; i < n;) {
        i = minMaxColumn(samples, i, perSecond, values, column);
        for (std::size_t k = 0; k < m; ++k)
            for (int p = 0; p < column[k].n; ++p) out[k].append(column[k].p[p]);
    }
    return out;
}

std::size_t minMaxColumn(std::span<const Sample> samples, std::size_t i, double perSecond,
                         std::span<const SampleValue> values, std::span<ColumnPoints> out) {
    const std::size_t n = samples.size();
    if (i >= n) {
        for (ColumnPoints& c : out) c.n = 0;
        return n;
    }
    const double column = std::floor(samples[i].t * perSecond);
    std::size_t end = i + 1;
    while (end < n && std::floor(samples[end].t * perSecond) == column) ++end;
    // Up to eight values per pass over the column (the small charts read six).
    constexpr std::size_t kChunk = 8;
    for (std::size_t k0 = 0; k0 < values.size(); k0 += kChunk) {
        const std::size_t m = std::min(kChunk, values.size() - k0);
        std::size_t lo[kChunk], hi[kChunk];
        double vlo[kChunk], vhi[kChunk];
        for (std::size_t k = 0; k < m; ++k) {
            lo[k] = hi[k] = i;
            vlo[k] = vhi[k] = values[k0 + k](samples[i]);
        }
        for (std::size_t j = i + 1; j < end; ++j)
            for (std::size_t k = 0; k < m; ++k) {
                const double v = values[k0 + k](samples[j]);
                if (v < vlo[k]) vlo[k] = v, lo[k] = j;
                if (v > vhi[k]) vhi[k] = v, hi[k] = j;
            }
        for (std::size_t k = 0; k < m; ++k) {
            const bool minFirst = lo[k] <= hi[k];
            const std::size_t a = minFirst ? lo[k] : hi[k], b = minFirst ? hi[k] : lo[k];
            ColumnPoints& c = out[k0 + k];
            c.p[0] = {samples[a].t, minFirst ? vlo[k] : vhi[k]};
            c.n = 1;
            if (b != a) c.p[c.n++] = {samples[b].t, minFirst ? vhi[k] : vlo[k]};
        }
    }
    return end;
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
