#pragma once
// The offscreen platform with one screen of a given size, for the tests of the window
// on a small projector, a hall's and a scaled desktop: "WxH" or "WxH@scale", taken from
// the first argument when it is one (QTest gets the rest).
#include <QByteArray>
#include <QDir>
#include <QFile>
#include <QList>
#include <QString>
#include <QTemporaryDir>
#include <cstring>
#include <vector>

namespace sa::test {

// Sets QT_QPA_PLATFORM (and QT_SCALE_FACTOR for "@scale") before the QApplication, with
// the screen's config file and XDG_RUNTIME_DIR in dir; false if the file cannot be written.
inline bool useOffscreenScreen(const QByteArray& spec, const QTemporaryDir& dir) {
    const QList<QByteArray> parts = spec.split('@');
    const QList<QByteArray> wh = parts[0].split('x');
    const QString config = QDir(dir.path()).filePath("screen.json");
    QFile f(config);
    if (!f.open(QIODevice::WriteOnly)) return false;
    f.write(QString(R"({"screens": [{"name": "test", "x": 0, "y": 0, "width": %1, "height": %2}]})")
                .arg(wh.value(0).toInt())
                .arg(wh.value(1).toInt())
                .toUtf8());
    f.close();
    qputenv("QT_QPA_PLATFORM", ("offscreen:configfile=" + config).toUtf8());
    if (parts.size() > 1) qputenv("QT_SCALE_FACTOR", parts[1]);
    qputenv("XDG_RUNTIME_DIR", dir.path().toUtf8());  // private (0700), as Qt wants it
    return true;
}

// The screen the first argument names, or `fallback`; the other arguments in `rest`.
inline QByteArray screenArgument(int argc, char** argv, const char* fallback,
                                 std::vector<char*>& rest) {
    QByteArray spec = fallback;
    rest = {argv[0]};
    for (int i = 1; i < argc; ++i) {
        if (i == 1 && std::strchr(argv[i], 'x') && argv[i][0] != '-')
            spec = argv[i];
        else
            rest.push_back(argv[i]);
    }
    return spec;
}

}  // namespace sa::test
