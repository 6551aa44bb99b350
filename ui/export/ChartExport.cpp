#include "export/ChartExport.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <algorithm>
#include <memory>

#include "control/ControllerRegistry.h"
#include "io/AtomicFile.h"
#include "io/ExportRecord.h"
#include "io/StagedFiles.h"
#include "runs/RunList.h"
#include "runs/RunRecord.h"

namespace sa::ui {

QString figureSizeProblem(const FigureSize& size) {
    const QSize p = size.pixels;
    if (p.width() < kMinFigurePixels || p.height() < kMinFigurePixels ||
        p.width() > kMaxFigurePixels || p.height() > kMaxFigurePixels)
        return QStringLiteral("each side must lie in [%1, %2] px")
            .arg(kMinFigurePixels)
            .arg(kMaxFigurePixels);
    if (!(size.dpi >= kMinFigureDpi && size.dpi <= kMaxFigureDpi))
        return QStringLiteral("the resolution must lie in [%1, %2] dpi")
            .arg(kMinFigureDpi)
            .arg(kMaxFigureDpi);
    const QSize l = size.layout();
    if (l.width() < kMinLayout.width() || l.height() < kMinLayout.height())
        return QStringLiteral(
                   "%1 × %2 px at %3 dpi is %4 × %5 px of a 96-dpi screen, too small for a "
                   "chart's text (at least %6 × %7): more pixels or fewer dpi")
            .arg(p.width())
            .arg(p.height())
            .arg(size.dpi)
            .arg(l.width())
            .arg(l.height())
            .arg(kMinLayout.width())
            .arg(kMinLayout.height());
    return {};
}

std::optional<ChartPanel::Chart> chartByStem(const QString& stem) {
    for (int c = 0; c < ChartPanel::ChartCount; ++c)
        if (stem == ChartPanel::stem(ChartPanel::Chart(c))) return ChartPanel::Chart(c);
    return std::nullopt;
}

namespace {

// The time range of the export: the window's as its charts show it, or the whole history.
std::pair<double, double> timeRange(const ChartPanel& shown, const RunList& runs, bool wholeRun) {
    if (!wholeRun) {
        const AxisRanges r = shown.plot(ChartPanel::Positions).ranges();
        return {r.x0, r.x1};
    }
    double t0 = 0.0, t1 = 0.0;
    bool any = false;
    for (const RunView& r : runs.runs()) {
        if (!exported(runs, r) || r.history.empty()) continue;
        const double a = r.history.samples().front().t, b = r.history.samples().back().t;
        t0 = any ? std::min(t0, a) : a;
        t1 = any ? std::max(t1, b) : b;
        any = true;
    }
    return {t0, std::max(t1, t0 + 1e-6)};
}

}  // namespace

std::optional<QStringList> exportCharts(const ChartPanel& shown, const RunList& runs,
                                        const ChartExportOptions& o, QString* error) {
    if (const QString why = figureSizeProblem(o.size); !why.isEmpty()) {
        *error = why;
        return std::nullopt;
    }
    if (!o.png && !o.svg && !o.pdf) {
        *error = QStringLiteral("no format chosen (PNG, SVG, PDF)");
        return std::nullopt;
    }
    const auto [t0, t1] = timeRange(shown, runs, o.wholeRun);
    const RunView* sel = runs.selected();
    const std::string_view state =
        sel ? controllerEntry(sel->applied.control.controller.kind).stateName : "";

    // Fresh charts at the figure's layout size: the window's own stay as they are.
    ChartPanel panel;
    panel.setAttribute(Qt::WA_DontShowOnScreen);
    if (sel) panel.setLaw(sel->applied.control);
    panel.setStateName(QString::fromUtf8(state.data(), qsizetype(state.size())));
    std::vector<ChartPanel::Chart> charts = o.charts;
    if (charts.empty())
        for (int c = 0; c < ChartPanel::ChartCount; ++c)
            if (c != ChartPanel::State || panel.showsState())
                charts.push_back(ChartPanel::Chart(c));
    const QSize layout = o.size.layout();
    // The curves as fine as the figure's pixels, not as its layout's.
    panel.setFigureDetail(double(o.size.pixels.width()) / layout.width());
    for (int c = 0; c < ChartPanel::ChartCount; ++c) {
        QWidget* chart = panel.plot(ChartPanel::Chart(c)).widget();
        chart->setParent(nullptr);  // each chart alone, at the figure's size
        chart->setAttribute(Qt::WA_DontShowOnScreen);
        chart->resize(layout);
        chart->show();
    }
    QCoreApplication::processEvents();
    std::vector<RunCurves> curves;
    for (const RunView& r : runs.runs())
        if (exported(runs, r)) curves.push_back({r.history.since(t0), r.colour, r.name});
    panel.showRuns(curves, t0, t1);
    if (o.wholeRun)  // a figure of a whole run: tick-friendly ends (0, 5, 10 s)
        for (int c = 0; c < ChartPanel::ChartCount; ++c)
            if (ChartPanel::Chart(c) != ChartPanel::Phase)
                panel.plot(ChartPanel::Chart(c)).setXRange(t0, t1, true);
    QCoreApplication::processEvents();
    panel.flushChanges();

    io::ExportRecord record = recordRuns(runs, "charts", t0, t1);
    const QDir dir(o.dir);
    QStringList paths;
    for (ChartPanel::Chart c : charts)
        for (const auto& [suffix, on] : {std::pair{"png", o.png}, {"svg", o.svg}, {"pdf", o.pdf}})
            if (on) {
                paths << dir.filePath(QString(ChartPanel::stem(c)) + '.' + suffix);
                record.files.push_back(QFileInfo(paths.back()).fileName().toStdString());
            }
    const QByteArray json = io::exportRecordJson(record);
    const QString caption = QString::fromStdString(io::exportCaption(record));
    io::StagedFiles files;
    bool ok = io::makeDirectory(o.dir, error);
    for (int i = 0; ok && i < paths.size(); ++i) {
        const QString& path = paths[i];
        const std::optional<ChartPanel::Chart> c = chartByStem(QFileInfo(path).completeBaseName());
        Plot& plot = panel.plot(*c);
        const std::optional<QByteArray> bytes = widgetImage(
            *plot.widget(), QFileInfo(path).suffix(), o.size, {plot.title(), caption, json}, error);
        if (!bytes && error) *error = path + ": " + *error;
        ok = bytes && files.stage(path, *bytes, error);
    }
    paths << io::recordPathFor(dir.filePath("charts"));  // the figures' record: charts.json
    ok = ok && files.stage(paths.back(), json, error) && files.commit(error);
    for (int c = 0; c < ChartPanel::ChartCount; ++c)
        delete panel.plot(ChartPanel::Chart(c)).widget();
    if (!ok) return std::nullopt;
    return paths;
}

}  // namespace sa::ui
