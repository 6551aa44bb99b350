#include "plot/FigureImage.h"

#include <QBuffer>
#include <QFileInfo>
#include <QImage>
#include <QPainter>
#include <QPdfWriter>
#include <QSvgGenerator>
#include <QWidget>
#include <algorithm>

#include "io/AtomicFile.h"

#ifndef SLIDINGARM_VERSION
#define SLIDINGARM_VERSION "unknown"
#endif

namespace sa::ui {

QSize FigureSize::layout() const {
    const double k = 96.0 / dpi;
    return {std::max(1, qRound(pixels.width() * k)), std::max(1, qRound(pixels.height() * k))};
}

std::optional<QByteArray> widgetImage(QWidget& widget, const QString& suffix,
                                      const FigureSize& size, const FigureText& text,
                                      QString* error) {
    const QSize layout = widget.size();
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    const QString software = QStringLiteral("slidingarm " SLIDINGARM_VERSION);
    if (suffix == "png") {
        QImage image(size.pixels, QImage::Format_ARGB32_Premultiplied);
        image.fill(Qt::white);
        // Drawn at the layout size, scaled to the pixels: text and lines stay sharp.
        image.setDevicePixelRatio(double(size.pixels.width()) / layout.width());
        QPainter p(&image);
        p.scale(double(size.pixels.width()) / (layout.width() * image.devicePixelRatio()),
                double(size.pixels.height()) / (layout.height() * image.devicePixelRatio()));
        widget.render(&p);
        p.end();
        image.setDevicePixelRatio(1.0);
        const int perMetre = qRound(size.dpi / 0.0254);
        image.setDotsPerMeterX(perMetre);
        image.setDotsPerMeterY(perMetre);
        image.setText("Software", software);
        if (!text.title.isEmpty()) image.setText("Title", text.title);
        if (!text.caption.isEmpty()) image.setText("Description", text.caption);
        if (!text.record.isEmpty()) image.setText("slidingarm", QString::fromUtf8(text.record));
        if (!image.save(&buffer, "PNG")) {
            if (error) *error = "PNG encoding failed";
            return std::nullopt;
        }
    } else if (suffix == "svg") {
        QSvgGenerator svg;
        svg.setOutputDevice(&buffer);
        svg.setSize(layout);
        svg.setViewBox(QRect(QPoint(), layout));
        svg.setResolution(96);  // width and height in mm: the figure's physical size
        svg.setTitle(text.title.isEmpty() ? widget.windowTitle() : text.title);
        QString desc = text.caption.isEmpty() ? software : text.caption;
        if (!text.record.isEmpty()) desc += "\n" + QString::fromUtf8(text.record);
        svg.setDescription(desc);
        QPainter p(&svg);
        widget.render(&p);
    } else if (suffix == "pdf") {
        QPdfWriter pdf(&buffer);
        pdf.setPageSize(QPageSize(QSizeF(layout) * 0.75, QPageSize::Point));  // 96 dpi px → pt
        pdf.setPageMargins(QMarginsF());
        pdf.setResolution(96);
        pdf.setCreator(software);
        pdf.setTitle(text.title);
        QPainter p(&pdf);
        widget.render(&p);
    } else {
        if (error) *error = "unknown image type (png, svg or pdf)";
        return std::nullopt;
    }
    buffer.close();
    return bytes;
}

bool writeWidgetImage(QWidget& widget, const QString& path, QString* error) {
    const std::optional<QByteArray> bytes =
        widgetImage(widget, QFileInfo(path).suffix().toLower(), {widget.size(), 96.0}, {}, error);
    if (!bytes) {
        if (error) *error = path + ": " + *error;
        return false;
    }
    return io::writeFileAtomically(path, *bytes, error);
}

}  // namespace sa::ui
