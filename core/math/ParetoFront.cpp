#include "math/ParetoFront.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sa {

std::vector<std::size_t> paretoFront(std::span<const ParetoPoint> points) {
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < points.size(); ++i)
        if (std::isfinite(points[i].x) && std::isfinite(points[i].y)) order.push_back(i);
    // By x, then y, then first seen: a sweep keeps each point whose y is below every y
    // before it, which is exactly a point that nothing of smaller or equal x dominates.
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        if (points[a].x != points[b].x) return points[a].x < points[b].x;
        return points[a].y < points[b].y;
    });
    std::vector<std::size_t> front;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i : order) {
        if (points[i].y < best) {
            front.push_back(i);
            best = points[i].y;
        }
    }
    return front;
}

}  // namespace sa
