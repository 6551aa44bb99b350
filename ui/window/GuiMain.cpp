// `slidingarm gui [--scenario F|:preset] [--run-for S] [--screenshot F.png] [--quit]`
#include "window/GuiMain.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QIcon>
#include <QTimer>
#include <cstdio>
#include <optional>
#include <string_view>

#include "export/ChartExport.h"
#include "export/ClipRecorder.h"
#include "params/Param.h"
#include "plot/FigureImage.h"
#include "run/ExitCodes.h"
#include "sim/FieldPath.h"
#include "window/GuiOptions.h"
#include "window/MainWindow.h"
#include "window/Presentation.h"
#include "window/Profiling.h"
#include "window/ScriptPlan.h"

#ifndef SLIDINGARM_VERSION
#define SLIDINGARM_VERSION "unknown"
#endif

namespace sa::ui {

namespace {

void fail(const QString& message) {
    std::fprintf(stderr, "slidingarm gui: %s\n", qPrintable(message));
}

// True when the arguments ask only for help, which must work without a display.
bool wantsHelp(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
        const std::string_view a = argv[i];
        if (a == "-h" || a == "--help" || a == "--help-all") return true;
    }
    return false;
}

// The clip and the chart figures a scripted run asked for; false (said on stderr) on failure.
bool writeFigures(const MainWindow& window, const GuiOptions& o, ClipRecorder* clip) {
    QString error;
    if (clip) {
        if (!clip->stop(&error)) {
            fail(error);
            return false;
        }
        std::printf("clip %s: %ld frames at %d per second, %.3f s\n", qPrintable(o.record),
                    clip->frames(), clip->fps(), double(clip->frames()) / clip->fps());
    }
    if (o.exportCharts.isEmpty()) return true;
    ChartExportOptions e;
    e.dir = o.exportCharts;
    e.size = {o.exportPixels, o.exportDpi};
    if (const auto c = chartByStem(o.exportChart)) e.charts = {*c};
    e.png = o.exportPng;
    e.svg = o.exportSvg;
    e.pdf = o.exportPdf;
    e.wholeRun = o.exportWholeRun;
    const std::optional<QStringList> files =
        exportCharts(window.charts(), window.runs(), e, &error);
    if (!files) {
        fail(error);
        return false;
    }
    for (const QString& f : *files) std::printf("wrote %s\n", qPrintable(f));
    return true;
}

}  // namespace

int guiMain(int argc, char** argv) {
    if (wantsHelp(argc, argv)) {
        QCoreApplication help(argc, argv);
        QCoreApplication::setApplicationVersion(SLIDINGARM_VERSION);
        QCommandLineParser args;
        describeGuiOptions(args);
        args.process(help);  // prints the help and exits
        return kExitOk;
    }
    QApplication app(argc, argv);
    QApplication::setOrganizationName("slidingarm");
    QApplication::setApplicationName("slidingarm");
    QApplication::setApplicationVersion(SLIDINGARM_VERSION);
    // Matches the installed .desktop file, so desktops pair the window with its menu entry.
    QGuiApplication::setDesktopFileName("io.github.slidingarm.slidingarm");
    QApplication::setWindowIcon(QIcon(":/icons/io.github.slidingarm.slidingarm.svg"));

    QString error;
    const std::optional<GuiOptions> options =
        parseGuiOptions(QCoreApplication::arguments(), &error);
    if (!options) {
        fail(error);
        return kExitBadInput;
    }
    const GuiOptions& o = *options;

    MainWindow window(o.usesSavedSettings());
    window.setSpeed(o.speed);
    if (o.timeWindow > 0.0) window.setTimeWindow(o.timeWindow);
    if (!o.scenario.isEmpty() && !window.loadScenario(o.scenario, &error)) {
        fail(error);
        return kExitBadInput;
    }
    if (o.duration > 0.0) {
        Scenario s = window.base();
        s.loop.duration = o.duration;
        try {
            validate(s);  // duration × rate within its bound
        } catch (const ValidationError& e) {
            fail(QStringLiteral("--duration: %1").arg(QString::fromUtf8(e.what())));
            return kExitBadInput;
        }
        window.useScenario(s);
    }
    if (!o.compare.empty()) window.compare(o.compare);
    if (o.lesson >= 0) {
        window.openLesson(o.lesson);
        window.setSpeed(o.speed);
        if (o.timeWindow > 0.0) window.setTimeWindow(o.timeWindow);
    }
    // The branch's settings: the first run's, with the --set changes, checked as a whole.
    Scenario first = window.base();
    if (!o.compare.empty()) first.control.controller.kind = o.compare.front();
    Scenario branched = first;
    for (const auto& [path, v] : o.sets) findScenarioField(path)->set(branched, v);
    try {
        validate(branched);
    } catch (const ValidationError& e) {
        fail(QStringLiteral("--set: %1").arg(QString::fromUtf8(e.what())));
        return kExitBadInput;
    }
    // The stops on the runs' control grid; a branch that cannot be made is refused here.
    const std::optional<ScriptPlan> plan = planScript(o, first, branched, &error);
    if (!plan) {
        fail(error);
        return kExitBadInput;
    }
    for (const QString& note : plan->notes) std::printf("note: %s\n", qPrintable(note));
    if (o.size.isValid()) {
        window.placeRunsDock(o.size.height());
        window.resize(o.size.expandedTo(window.minimumSizeHint()));
    }
    window.show();
    if (o.presentation) window.presentation().setPresenting(true);
    ClipRecorder* clip = nullptr;
    if (!o.record.isEmpty()) {
        QCoreApplication::processEvents();  // laid out at its size before the first frame
        clip = new ClipRecorder(window);
        const auto area = o.recordView ? ClipRecorder::Area::View : ClipRecorder::Area::Window;
        if (!clip->start(o.record, area, &error)) {
            fail(error);
            return kExitFailure;
        }
    }

    const QString& shot = o.screenshot;
    const bool quit = o.quit;
    // A scripted run that diverges says so and exits 3, as `slidingarm run` does; one
    // whose branch was not made (or the worker refused it) says why and exits 1.
    QString divergence, refused;
    QObject::connect(&window.worker(), &SimulationWorker::diverged, &window,
                     [&](const QString& m) { divergence = m; });
    QObject::connect(&window.worker(), &SimulationWorker::settingsRefused, &window,
                     [&](const QString& m) { refused = m; });
    auto finish = [&] {
        window.refreshFrame();
        QCoreApplication::processEvents();
        if (!shot.isEmpty()) {
            QString error;
            if (!writeWidgetImage(window, shot, &error)) {
                fail(error);
                QCoreApplication::exit(kExitFailure);
                return;
            }
            std::printf("screenshot %s at t = %.3f s\n", qPrintable(shot), window.simTime());
        }
        if (!writeFigures(window, o, clip)) {
            QCoreApplication::exit(kExitFailure);
            return;
        }
        if (!divergence.isEmpty()) fail(divergence);
        if (!refused.isEmpty()) fail(refused);
        const int code = !divergence.isEmpty() ? kExitDiverged
                         : !refused.isEmpty()  ? kExitFailure
                                               : kExitOk;
        if (quit) window.close(), QCoreApplication::exit(code);
    };

    // A profile starts at once, or after --run-for: the window runs there as fast as it
    // goes, then profiles at --speed (a 60 s window full, a run added at t = 60 s).
    auto profile = [&] {
        if (window.runStatus() != RunStatus::Running)
            fail(QStringLiteral("the runs ended at t = %1 s (loop.duration, or a divergence): "
                                "the profile times a finished set; see --duration")
                     .arg(window.simTime()));
        if (o.profileSeconds > 0)
            printFrameProfile(profileFrames(window, o.profileSeconds));
        else if (o.latencyCount > 0)
            printLatencyProfile(profileLatency(window, o.latencyCount));
        else
            printCatchUpProfile(profileCatchUp(window, o.catchUpCount));
        finish();
        if (!quit) window.close(), QCoreApplication::quit();
    };
    // Each stop is waited for by the rule the worker pauses by, on the grid's times: a
    // stop between two steps no longer waits for a step that never comes.
    const double dt = plan->dt;
    if (o.profiling() && o.runFor > 0.0) {
        window.setSpeed(SimulationWorker::kAsFastAsPossible);
        window.setStopTime(plan->runFor());
        QObject::connect(&window, &MainWindow::batchTaken, &window, [&](double t, quint64) {
            const bool over = window.runStatus() != RunStatus::Running;
            if ((!SimulationWorker::reachedStop(t, plan->runFor(), dt) && !over) ||
                window.worker().running())
                return;
            QObject::disconnect(&window, &MainWindow::batchTaken, nullptr, nullptr);
            window.setStopTime(-1.0);
            window.setSpeed(o.speed);
            QTimer::singleShot(50, &window, profile);  // a frame shows the window full
        });
        window.setRunning(true);
    } else if (o.profiling()) {
        QTimer::singleShot(0, &window, profile);
    } else if (o.runFor > 0.0) {
        const double runFor = plan->runFor();
        // With --branch-at, a first stop there: the branch, then on to --run-for.
        double stop = plan->branchStep > 0 ? plan->branchAt() : runFor;
        window.setStopTime(stop);
        QObject::connect(
            &window, &MainWindow::batchTaken, &window, [&, stop](double t, quint64) mutable {
                // Paused at the stop, or earlier at loop.duration or a divergence.
                const bool over = window.runStatus() != RunStatus::Running;
                if ((!SimulationWorker::reachedStop(t, stop, dt) && !over) ||
                    window.worker().running())
                    return;
                if (stop < runFor) {  // the branch is due
                    window.setCursorTime(stop);
                    if (over || !window.branchHere(&branched)) {
                        refused = QStringLiteral(
                                      "--branch-at = %1: no branch made; the first "
                                      "run stopped at t = %2 s")
                                      .arg(o.branchAt)
                                      .arg(window.simTime());
                    } else {
                        stop = runFor;
                        window.setStopTime(runFor);
                        window.setRunning(true);
                        return;
                    }
                }
                QObject::disconnect(&window, &MainWindow::batchTaken, nullptr, nullptr);
                QTimer::singleShot(50, &window, finish);  // let a frame show the last samples
            });
        window.setRunning(true);
    } else if (o.scripted()) {
        QTimer::singleShot(200, &window, finish);
    }
    return QApplication::exec();
}

}  // namespace sa::ui
