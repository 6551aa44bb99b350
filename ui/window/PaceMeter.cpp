#include "window/PaceMeter.h"

#include <QCoreApplication>

namespace sa::ui {

void PaceMeter::take(double wall, double sim) {
    if (!points_.empty() && sim < points_.back().second) points_.clear();  // the clock went back
    points_.emplace_back(wall, sim);
    while (points_.size() > 2 && points_.back().first - points_.front().first > kSpan)
        points_.pop_front();
}

QString PaceMeter::text(bool running) const {
    if (!running) return QCoreApplication::translate("PaceMeter", "paused");
    if (points_.size() < 2 || points_.back().first <= points_.front().first)
        return QCoreApplication::translate("PaceMeter", "— real time");
    const double rtf = (points_.back().second - points_.front().second) /
                       (points_.back().first - points_.front().first);
    return QCoreApplication::translate("PaceMeter", "%1× real time").arg(rtf, 0, 'f', 2);
}

}  // namespace sa::ui
