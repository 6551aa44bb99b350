#include "window/ScreenFit.h"

#include <algorithm>

namespace sa::ui {

QRect openingGeometry(const QRect& available, QSize preferred, QSize minimum) {
    const int w = std::max(minimum.width(),
                           std::min(preferred.width(), int(available.width() * kScreenShare)));
    const int h = std::max(minimum.height(),
                           std::min(preferred.height(), int(available.height() * kScreenShare)));
    QRect r(0, 0, w, h);
    r.moveCenter(available.center());
    // A minimum larger than the screen: keep the top left corner (title bar, menus) on it.
    r.moveLeft(std::max(r.left(), available.left()));
    r.moveTop(std::max(r.top(), available.top()));
    return r;
}

}  // namespace sa::ui
