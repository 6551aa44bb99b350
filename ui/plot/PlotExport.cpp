#include "plot/PlotExport.h"

#include <QApplication>
#include <QDir>
#include <memory>

#include "io/AtomicFile.h"
#include "plot/ChartPanel.h"
#include "plot/FigureImage.h"

namespace sa::ui {

namespace {
// One chart per file, at this size (px); the window's charts at print size.
constexpr int kWidth = 960;
constexpr int kHeight = 540;
}  // namespace

bool writePlots(const std::vector<Sample>& samples, const QString& dir, QString* error) {
    // Qt Charts draws with widgets, so a QApplication is needed; the command
    // line may not have one: make an offscreen one for the time of the export.
    std::unique_ptr<QApplication> own;
    if (!qobject_cast<QApplication*>(QCoreApplication::instance())) {
        if (QCoreApplication::instance()) {
            if (error) *error = "writePlots needs a QApplication (or none at all)";
            return false;
        }
        if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
        static int argc = 1;
        static char name[] = "slidingarm";
        static char* argv[] = {name, nullptr};
        own = std::make_unique<QApplication>(argc, argv);
    }
    if (!io::makeDirectory(dir, error)) return false;
    ChartPanel panel;
    panel.setAttribute(Qt::WA_DontShowOnScreen);
    panel.resize(kWidth, kHeight);
    const double t1 = samples.empty() ? 1.0 : std::max(samples.back().t, 1e-6);
    for (int c = 0; c < ChartPanel::State; ++c) {
        QWidget* w = panel.plot(ChartPanel::Chart(c)).widget();
        w->setParent(nullptr);  // each chart alone, at full size
        w->setAttribute(Qt::WA_DontShowOnScreen);
        w->resize(kWidth, kHeight);
        w->show();
    }
    QCoreApplication::processEvents();
    panel.showSamples(samples, 0.0, t1);
    // A figure of a whole run, not a scrolling window: round the time axis to tick-friendly
    // numbers (0, 5, 10, ... rather than 4.99975, 9.9995, ...).
    for (int c = 0; c < ChartPanel::State; ++c)
        if (ChartPanel::Chart(c) != ChartPanel::Phase)
            panel.plot(ChartPanel::Chart(c)).setXRange(0.0, t1, true);
    QCoreApplication::processEvents();
    bool ok = true;
    for (int c = 0; c < ChartPanel::State && ok; ++c) {
        QWidget* w = panel.plot(ChartPanel::Chart(c)).widget();
        const QString stem = QDir(dir).filePath(ChartPanel::stem(ChartPanel::Chart(c)));
        ok = writeWidgetImage(*w, stem + ".png", error) &&
             writeWidgetImage(*w, stem + ".svg", error);
    }
    for (int c = 0; c < ChartPanel::State; ++c) delete panel.plot(ChartPanel::Chart(c)).widget();
    return ok;
}

}  // namespace sa::ui
