#include "plot/ChartGrid.h"

#include <algorithm>

namespace sa::ui {

std::vector<ChartPlace> placeCharts(std::span<const int> layout, std::span<const int> priority,
                                    int rows) {
    std::size_t n = priority.size();
    if (rows > 0) n = std::min(n, std::size_t(2 * rows));
    const std::span<const int> shown = priority.first(n);
    std::vector<ChartPlace> out;
    for (int c : layout) {
        if (std::find(shown.begin(), shown.end(), c) == shown.end()) continue;
        // The first of an odd number takes a row of its own; the rest go two by two.
        const int k = int(out.size()) + int(n % 2);
        if (out.empty() && n % 2 == 1)
            out.push_back({c, 0, 0, 2});
        else
            out.push_back({c, k / 2, k % 2, 1});
    }
    return out;
}

int rowsThatFit(int height, int rowHeight, int spacing) {
    if (rowHeight <= 0) return 1;
    return std::max(1, (height + spacing) / (rowHeight + spacing));
}

}  // namespace sa::ui
