// Renders the scalable icon into the hicolor PNG sizes, once, by hand:
//   slidingarm_render_icon <icon.svg> <hicolor dir>
// writes <hicolor dir>/NxN/apps/<icon name>.png for each size below. The PNGs
// are committed so that a build needs no SVG rasteriser (docs/packaging.md).
#include <QDir>
#include <QFileInfo>
#include <QGuiApplication>
#include <QImage>
#include <QPainter>
#include <QSvgRenderer>
#include <array>
#include <cstdio>

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    QGuiApplication app(argc, argv);
    if (argc != 3) {
        std::fprintf(stderr, "usage: %s <icon.svg> <hicolor dir>\n", argv[0]);
        return 2;
    }
    const QString svgPath = QString::fromLocal8Bit(argv[1]);
    QSvgRenderer renderer(svgPath);
    if (!renderer.isValid()) {
        std::fprintf(stderr, "%s: not a valid SVG\n", argv[1]);
        return 1;
    }
    const QString name = QFileInfo(svgPath).completeBaseName();
    const QDir hicolor(QString::fromLocal8Bit(argv[2]));
    // The sizes desktops look up first (freedesktop icon theme spec).
    constexpr std::array sizes{16, 24, 32, 48, 64, 128, 256};
    for (int size : sizes) {
        const QString sub = QStringLiteral("%1x%1/apps").arg(size);
        if (!hicolor.mkpath(sub)) {
            std::fprintf(stderr, "cannot create %s\n", qPrintable(hicolor.filePath(sub)));
            return 1;
        }
        QImage image(size, size, QImage::Format_ARGB32_Premultiplied);
        image.fill(Qt::transparent);
        QPainter painter(&image);
        painter.setRenderHint(QPainter::Antialiasing);
        renderer.render(&painter);
        painter.end();
        const QString out =
            hicolor.filePath(sub + QLatin1Char('/') + name + QStringLiteral(".png"));
        if (!image.save(out, "PNG")) {
            std::fprintf(stderr, "cannot write %s\n", qPrintable(out));
            return 1;
        }
        std::printf("%s\n", qPrintable(out));
    }
    return 0;
}
