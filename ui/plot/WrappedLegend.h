#pragma once
/// @file WrappedLegend.h
/// A chart's legend that wraps onto more lines where Qt Charts' own, one row, would elide
/// its names (several runs' names, or presentation text): each entry a short stroke in
/// its curve's colour and dash, then its name whole; entries break between, never inside.

#include <QFont>
#include <QPen>
#include <QString>
#include <vector>

class QChart;
class QGraphicsTextItem;

namespace sa::ui {

class WrappedLegend {
  public:
    struct Entry {
        QString name;
        QPen pen;
    };

    explicit WrappedLegend(QChart* chart);

    /// The width Qt Charts' row takes for these entries in font f, px (a marker and gaps
    /// beside each name): where it exceeds the chart's, it elides.
    [[nodiscard]] static double rowWidth(const std::vector<Entry>& entries, const QFont& f);
    /// Whether the entries need the wrapped lines in place of Qt Charts' row: where the row
    /// would elide (wider than width px), or where two entries share a colour, which Qt
    /// Charts' squares alone would not tell apart (the lines draw each entry's stroke).
    [[nodiscard]] static bool needed(const std::vector<Entry>& entries, const QFont& f,
                                     double width);
    /// Shows the entries wrapped to width px (none: hidden); returns the height it needs
    /// under the chart's axes, px (0 when hidden): the chart's bottom margin grows by it.
    int show(const std::vector<Entry>& entries, const QFont& f, double width);
    /// The same within most px of height where it can: beyond, the text steps down, to 60 %
    /// of f at least, so that a small chart keeps its plot and x axis.
    int showWithin(const std::vector<Entry>& entries, const QFont& f, double width, double most);
    /// Puts the lines at the chart's foot, under the x axis' title: left px from its left
    /// edge, bottom px (the chart's own margin) above its bottom edge.
    void place(double left, double bottom);
    [[nodiscard]] bool shown() const;
    [[nodiscard]] QGraphicsTextItem* item() const { return text_; }

  private:
    QChart* chart_;
    QGraphicsTextItem* text_;  // owned by chart_
    int height_ = 0;
};

}  // namespace sa::ui
