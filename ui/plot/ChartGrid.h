#pragma once
/// @file ChartGrid.h
/// Where the charts sit in the panel's grid of two columns, and which of them show when
/// the panel has room for fewer rows than are wanted (presentation mode on a short
/// screen): those chosen most recently, never one squeezed below its least height.

#include <span>
#include <vector>

namespace sa::ui {

/// One shown chart's cell.
struct ChartPlace {
    int chart = 0;
    int row = 0, column = 0, columnSpan = 1;
    bool operator==(const ChartPlace&) const = default;
};

/// The charts of `priority` (wanted ones, the most wanted first) that `rows` rows of two
/// hold (rows ≤ 0: no limit), placed in the order of `layout`: in pairs, the first
/// across both columns when their number is odd.
[[nodiscard]] std::vector<ChartPlace> placeCharts(std::span<const int> layout,
                                                  std::span<const int> priority, int rows);

/// Rows of height `rowHeight` with `spacing` between them that fit in `height`; at least 1.
[[nodiscard]] int rowsThatFit(int height, int rowHeight, int spacing);

}  // namespace sa::ui
