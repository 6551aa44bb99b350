#pragma once
/// @file Palette.h
/// The colours of the window and of the figures, each spelled once: the runs' (the
/// ten-colour table of matplotlib, which plots of papers use) and the notes'.

#include <QColor>
#include <QString>

namespace sa::ui::colour {

inline constexpr QRgb kBlue = 0x1f77b4;
inline constexpr QRgb kOrange = 0xff7f0e;
inline constexpr QRgb kGreen = 0x2ca02c;
inline constexpr QRgb kRed = 0xd62728;
inline constexpr QRgb kPurple = 0x9467bd;
inline constexpr QRgb kBrown = 0x8c564b;
inline constexpr QRgb kPink = 0xe377c2;
inline constexpr QRgb kCyan = 0x17becf;

/// What went wrong: a refused value, an alert.
inline constexpr QRgb kAlert = 0xb00020;
/// A change that waits (applies at the next reset).
inline constexpr QRgb kWaiting = 0x8a6d00;

/// "#rrggbb" of c, for a style sheet, rich text or SVG.
inline QString hex(QRgb c) {
    return QColor(c).name();
}

/// The style sheet "color: #rrggbb;" of text in c.
inline QString textIn(QRgb c) {
    return QStringLiteral("color: %1;").arg(hex(c));
}

}  // namespace sa::ui::colour
