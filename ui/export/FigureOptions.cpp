// The window's command-line options for figures and clips (`gui --export-charts`, `--record`).
#include "export/FigureOptions.h"

#include <QDir>
#include <QFileInfo>
#include <QRegularExpression>

#include "export/ChartExport.h"
#include "export/ClipEncoder.h"
#include "export/ClipRecorder.h"
#include "io/OptionText.h"
#include "io/OutputPath.h"

namespace sa::ui {

QList<QCommandLineOption> figureOptions() {
    return {
        {"record",
         "Record a clip from the start to --run-for: .webm (VP9), .mp4 (H.264) or .gif; "
         "FILE.json beside it (e.g. clip.gif.json) says what made it.",
         "FILE"},
        {"record-area", "What the clip shows: window (all of it) or view (the arm and charts).",
         "window|view", "window"},
        {"export-charts",
         "At the end, write the charts as figures into DIR, with charts.json saying what "
         "made them.",
         "DIR"},
        {"export-size", "The figures' size, WIDTHxHEIGHT in px, or in mm with mm after it.",
         "WxH[mm]", "1800x1200"},
        {"export-dpi", "The figures' resolution, 72 to 1200 dpi.", "N", "300"},
        {"export-chart", "One chart only: positions, errors, torques, sliding, phase or state.",
         "NAME"},
        {"export-format", "Any of png, svg and pdf, e.g. png,svg.", "LIST", "png"},
        {"export-range", "window (the time window shown) or run (the whole run).", "window|run",
         "window"},
    };
}

bool readScreenshotOption(const QCommandLineParser& p, FigureRequest& o, QString* error) {
    if (!p.isSet("screenshot")) return true;
    const QString path = p.value("screenshot");
    const QString suffix = QFileInfo(path).suffix().toLower();  // as writeWidgetImage reads it
    const QString why = suffix != "png" && suffix != "svg" && suffix != "pdf"
                            ? QStringLiteral("must end in .png, .svg or .pdf")
                            : io::fileOutputProblem(path, true);
    if (!why.isEmpty()) {
        *error = io::optionError("--screenshot", path, why);
        return false;
    }
    o.screenshot = path;
    return true;
}

// --record FILE: a kind of clip this FFmpeg can write, into a folder that exists, over
// the run of --run-for, with room beside it for its record.
bool readRecordOptions(const QCommandLineParser& p, double runFor, FigureRequest& o,
                       QString* error) {
    if (p.isSet("record-area") && !p.isSet("record")) {
        *error =
            io::optionError("--record-area", p.value("record-area"), "goes with --record FILE");
        return false;
    }
    if (!p.isSet("record")) return true;
    const QString path = p.value("record");
    ClipKind kind{};
    QString why;
    if (ClipEncoder::kindFor(path, &kind, &why)) {
        why = io::fileOutputProblem(path, false);
        if (why.isEmpty()) why = ClipRecorder::recordProblem(path);
        if (why.isEmpty() && !(runFor > 0.0))
            why = QStringLiteral("needs --run-for, how long to record");
    }
    if (!why.isEmpty()) {
        *error = io::optionError("--record", path, why);
        return false;
    }
    o.record = path;
    const QString area = p.value("record-area");
    if (area != "window" && area != "view") {
        *error = io::optionError("--record-area", area, "must be window or view");
        return false;
    }
    o.recordView = area == "view";
    return true;
}

// --export-charts DIR with its size, resolution, chart, formats and time range.
bool readExportOptions(const QCommandLineParser& p, FigureRequest& o, QString* error) {
    if (!p.isSet("export-charts")) {
        for (const char* name :
             {"export-size", "export-dpi", "export-chart", "export-format", "export-range"})
            if (p.isSet(name)) {
                *error = io::optionError(QStringLiteral("--") + name, p.value(name),
                                         "goes with --export-charts DIR");
                return false;
            }
        return true;
    }
    o.exportCharts = p.value("export-charts");
    if (const QString why = io::folderOutputProblem(o.exportCharts); !why.isEmpty()) {
        *error = io::optionError("--export-charts", o.exportCharts, why);
        return false;
    }
    bool ok = false;
    o.exportDpi = p.value("export-dpi").toDouble(&ok);
    if (!ok || !(o.exportDpi >= kMinFigureDpi && o.exportDpi <= kMaxFigureDpi)) {
        *error = io::optionError(
            "--export-dpi", p.value("export-dpi"),
            QStringLiteral("must be a number in [%1, %2]").arg(kMinFigureDpi).arg(kMaxFigureDpi));
        return false;
    }
    static const QRegularExpression form(
        QStringLiteral("^([0-9]{1,5}(?:\\.[0-9]+)?)x([0-9]{1,5}(?:\\.[0-9]+)?)(mm)?$"));
    const QRegularExpressionMatch m = form.match(p.value("export-size"));
    const bool mm = m.hasMatch() && !m.captured(3).isEmpty();
    const double k = mm ? o.exportDpi / 25.4 : 1.0;
    const QSize px = m.hasMatch() ? QSize(qRound(m.captured(1).toDouble() * k),
                                          qRound(m.captured(2).toDouble() * k))
                                  : QSize();
    const QString sizeWhy = m.hasMatch() ? figureSizeProblem({px, o.exportDpi}) : QString();
    const bool fractionalPixels = !mm && m.captured(0).contains('.');
    const QString why = !m.hasMatch() ? QStringLiteral(
                                            "must be WIDTHxHEIGHT in px, or "
                                            "WIDTHxHEIGHTmm, e.g. 1800x1200 or 160x100mm")
                        : fractionalPixels ? QStringLiteral("pixels are whole numbers")
                                           : sizeWhy;
    if (!why.isEmpty()) {
        *error = io::optionError("--export-size", p.value("export-size"), why);
        return false;
    }
    o.exportPixels = px;
    if (p.isSet("export-chart")) {
        if (!chartByStem(p.value("export-chart"))) {
            *error = io::optionError("--export-chart", p.value("export-chart"),
                                     "must be positions, errors, torques, sliding, phase or state");
            return false;
        }
        o.exportChart = p.value("export-chart");
    }
    const QString formats = p.value("export-format");
    o.exportPng = o.exportSvg = o.exportPdf = false;
    for (const QString& f : formats.split(',')) {
        bool& on = f == "png" ? o.exportPng : f == "svg" ? o.exportSvg : o.exportPdf;
        if ((f != "png" && f != "svg" && f != "pdf") || on) {
            *error = io::optionError("--export-format", formats,
                                     "must list png, svg and pdf, each once, e.g. png,svg");
            return false;
        }
        on = true;
    }
    const QString range = p.value("export-range");
    if (range != "window" && range != "run") {
        *error = io::optionError("--export-range", range, "must be window or run");
        return false;
    }
    o.exportWholeRun = range == "run";
    return true;
}

}  // namespace sa::ui
