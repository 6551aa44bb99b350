#include "Export.h"

#include <QBuffer>
#include <QFileInfo>
#include <QImage>
#include <QPainter>
#include <QPdfWriter>
#include <QSvgGenerator>
#include <QWidget>

#include "RunList.h"
#include "io/AtomicFile.h"
#include "io/CsvCell.h"
#include "io/StreamedFile.h"
#include "io/TrajectoryCsv.h"

namespace sa::ui {

bool writeRunCsv(std::span<const Sample> samples, const QString& path, QString* error) {
    io::TrajectoryCsvWriter out(path);
    if (!out.open(error)) return false;
    for (const Sample& s : samples) out.add(s);
    return out.commit(error);
}

bool writeRunsCsv(const RunList& runs, const QString& path, QString* error) {
    io::StreamedFile out(path);
    if (!out.open(error)) return false;
    out.append(std::string("run,") + io::trajectoryCsvHeader() + "\n");
    std::string row;
    for (const RunView& r : runs.runs()) {
        std::string name;
        io::appendCsvCell(name, r.name.toStdString());
        for (const Sample& s : r.history.samples()) {
            row = name + ',';
            io::appendCsvRow(row, s);
            out.append(row);
        }
    }
    return out.commit(error);
}

bool writeWidgetImage(QWidget& widget, const QString& path, QString* error) {
    const QString suffix = QFileInfo(path).suffix().toLower();
    const QSize size = widget.size();
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    if (suffix == "png") {
        QImage image(size, QImage::Format_ARGB32_Premultiplied);
        image.fill(Qt::white);
        QPainter p(&image);
        widget.render(&p);
        p.end();
        if (!image.save(&buffer, "PNG")) {
            if (error) *error = path + ": PNG encoding failed";
            return false;
        }
    } else if (suffix == "svg") {
        QSvgGenerator svg;
        svg.setOutputDevice(&buffer);
        svg.setSize(size);
        svg.setViewBox(QRect(QPoint(), size));
        svg.setTitle(widget.windowTitle());
        svg.setDescription("slidingarm charts");
        QPainter p(&svg);
        widget.render(&p);
    } else if (suffix == "pdf") {
        QPdfWriter pdf(&buffer);
        pdf.setPageSize(QPageSize(QSizeF(size) * 0.75, QPageSize::Point));  // 96 dpi px → pt
        pdf.setPageMargins(QMarginsF());
        pdf.setResolution(96);
        pdf.setCreator("slidingarm");
        QPainter p(&pdf);
        widget.render(&p);
    } else {
        if (error) *error = path + ": unknown image type (png, svg or pdf)";
        return false;
    }
    buffer.close();
    return io::writeFileAtomically(path, bytes, error);
}

}  // namespace sa::ui
