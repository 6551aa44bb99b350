#pragma once
/// @file FigureImage.h
/// A widget (a chart, the charts, the window) drawn into a PNG, SVG or PDF file, atomically.

#include <QByteArray>
#include <QSize>
#include <QString>
#include <optional>

class QWidget;

namespace sa::ui {

/// A figure's size: `pixels` at `dpi`. The widget is laid out at the size a 96-dpi screen
/// gives that physical size (layout()), then drawn at dpi/96 device pixels per pixel, so
/// text keeps its size in points on paper.
struct FigureSize {
    QSize pixels;
    double dpi = 96.0;
    [[nodiscard]] QSize layout() const;
};

/// What an image says about itself: PNG text chunks ("Title", "Description", "Software",
/// and "slidingarm" holding the record's JSON) or the SVG's <title> and <desc>.
struct FigureText {
    QString title, caption;
    QByteArray record;
};

/// widget, drawn at its current size into pixels, as a PNG (with its resolution in pHYs),
/// SVG (width and height in mm) or PDF file's bytes, by suffix; nullopt and *error else.
std::optional<QByteArray> widgetImage(QWidget& widget, const QString& suffix,
                                      const FigureSize& size, const FigureText& text,
                                      QString* error);

/// Draws widget (e.g. a ChartPanel or one chart) into a PNG, SVG or PDF file,
/// chosen by the suffix of path, at the widget's size.
bool writeWidgetImage(QWidget& widget, const QString& path, QString* error);

}  // namespace sa::ui
