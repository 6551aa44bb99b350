#pragma once
/// @file ScreenFit.h
/// Where the window opens and how its docks sit, from the screen it opens on: in
/// the available area (no taskbar under it), in the screen's logical pixels, so a
/// scale factor (QT_SCALE_FACTOR, a desktop's 150 %) shrinks what fits rather than
/// growing the window past the screen.

#include <QRect>
#include <QSize>

namespace sa::ui {

/// The preferred size, shrunk to kScreenShare of the available area but never below
/// the minimum, centred in that area.
[[nodiscard]] QRect openingGeometry(const QRect& available, QSize preferred, QSize minimum);

/// The share of the available area a window may take when it opens.
inline constexpr double kScreenShare = 0.92;

/// Below this available width (logical px) the fuzzy model's dock joins the
/// settings as a tab, so the charts keep their width.
inline constexpr int kCompactWidth = 1500;
/// Below this available height (logical px) the Runs dock joins the settings as a tab
/// too, so the charts keep their height.
inline constexpr int kCompactHeight = 800;

}  // namespace sa::ui
