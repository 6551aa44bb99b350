// `slidingarm gui [--scenario F|:preset] [--run-for S] [--screenshot F.png] [--quit]`
#include "GuiMain.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QIcon>
#include <QTimer>
#include <cstdio>
#include <string_view>

#include "Export.h"
#include "MainWindow.h"
#include "Presentation.h"
#include "Profiling.h"

#ifndef SLIDINGARM_VERSION
#define SLIDINGARM_VERSION "unknown"
#endif

namespace sa::ui {

namespace {

void fail(const QString& message) {
    std::fprintf(stderr, "slidingarm gui: %s\n", qPrintable(message));
}

bool positiveNumber(QCommandLineParser& args, const QString& name, double& out) {
    if (!args.isSet(name)) return true;
    bool ok = false;
    out = args.value(name).toDouble(&ok);
    if (!ok || !(out > 0.0)) {
        fail(
            QString("--%1 = %2: must be a positive number of seconds").arg(name, args.value(name)));
        return false;
    }
    return true;
}

// The gui subcommand's options, shared by the window and by a display-less --help.
void describeOptions(QCommandLineParser& args) {
    args.setApplicationDescription("The interactive window: watch the arm, change gains live.");
    args.addHelpOption();
    args.addOptions({
        {"scenario", "Scenario file, or :preset (e.g. :paper-sine).", "F|:preset"},
        {"run-for", "Run until this simulated time, then pause.", "SECONDS"},
        {"screenshot", "After --run-for (or at once), save the window as PNG.", "FILE.png"},
        {"quit", "Exit after the screenshot or profile."},
        {"speed", "Sim time per wall time, 0.1 to 10; 0 for as fast as possible.", "X", "1"},
        {"profile-frames", "Run at the speed for this wall time and print frame times.", "SECONDS"},
        {"profile-latency",
         "Change a gain this many times while running and print the latency "
         "to the applied torque.",
         "COUNT"},
        {"time-window", "The charts' time window, 0.5 to 60 s.", "SECONDS"},
        {"fresh", "Ignore the settings and layout saved last time."},
        {"presentation", "Open in presentation mode (F11): full screen, larger text."},
    });
}

// True when the arguments ask only for help, which must work without a display.
bool wantsHelp(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
        const std::string_view a = argv[i];
        if (a == "-h" || a == "--help" || a == "--help-all") return true;
    }
    return false;
}

}  // namespace

int guiMain(int argc, char** argv) {
    if (wantsHelp(argc, argv)) {
        QCoreApplication help(argc, argv);
        QCoreApplication::setApplicationVersion(SLIDINGARM_VERSION);
        QCommandLineParser args;
        describeOptions(args);
        args.process(help);  // prints the help and exits
        return 0;
    }
    QApplication app(argc, argv);
    QApplication::setOrganizationName("slidingarm");
    QApplication::setApplicationName("slidingarm");
    QApplication::setApplicationVersion(SLIDINGARM_VERSION);
    // Matches the installed .desktop file, so desktops pair the window with its menu entry.
    QGuiApplication::setDesktopFileName("io.github.slidingarm.slidingarm");
    QApplication::setWindowIcon(QIcon(":/icons/io.github.slidingarm.slidingarm.svg"));

    QCommandLineParser args;
    describeOptions(args);
    args.process(app);

    double runFor = 0.0, profileSeconds = 0.0, timeWindow = 0.0;
    if (!positiveNumber(args, "run-for", runFor) ||
        !positiveNumber(args, "profile-frames", profileSeconds) ||
        !positiveNumber(args, "time-window", timeWindow))
        return 2;
    if (timeWindow > 0.0 && (timeWindow < 0.5 || timeWindow > 60.0)) {
        fail("--time-window = " + args.value("time-window") + ": must lie in [0.5, 60]");
        return 2;
    }
    bool ok = false;
    const double speed = args.value("speed").toDouble(&ok);
    if (!ok || speed < 0.0 || (speed > 0.0 && (speed < 0.1 || speed > 10.0))) {
        fail("--speed = " + args.value("speed") + ": must be 0 or lie in [0.1, 10]");
        return 2;
    }
    const int latencyCount =
        args.isSet("profile-latency") ? args.value("profile-latency").toInt() : 0;
    const bool scripted = args.isSet("run-for") || args.isSet("screenshot") || args.isSet("quit") ||
                          profileSeconds > 0 || latencyCount > 0;

    // Scripted runs start from the given scenario, never from last session's settings.
    MainWindow window(!scripted && !args.isSet("fresh"));
    window.setSpeed(speed);
    if (timeWindow > 0.0) window.setTimeWindow(timeWindow);
    if (args.isSet("scenario")) {
        QString error;
        if (!window.loadScenario(args.value("scenario"), &error)) {
            fail(error);
            return 2;
        }
    }
    window.show();
    if (args.isSet("presentation")) window.presentation().setPresenting(true);

    const QString shot = args.value("screenshot");
    const bool quit = args.isSet("quit");
    // A scripted run that diverges says so and exits 3, as `slidingarm run` does.
    QString divergence;
    QObject::connect(&window.worker(), &SimulationWorker::diverged, &window,
                     [&](const QString& m) { divergence = m; });
    auto finish = [&] {
        window.refreshFrame();
        QCoreApplication::processEvents();
        if (!shot.isEmpty()) {
            QString error;
            if (!writeWidgetImage(window, shot, &error)) {
                fail(error);
                QCoreApplication::exit(1);
                return;
            }
            std::printf("screenshot %s at t = %.3f s\n", qPrintable(shot), window.simTime());
        }
        if (!divergence.isEmpty()) fail(divergence);
        const int code = divergence.isEmpty() ? 0 : 3;
        if (quit) window.close(), QCoreApplication::exit(code);
    };

    if (profileSeconds > 0) {
        QTimer::singleShot(0, &window, [&] {
            printFrameProfile(profileFrames(window, profileSeconds));
            finish();
            if (!quit) window.close(), QCoreApplication::quit();
        });
    } else if (latencyCount > 0) {
        QTimer::singleShot(0, &window, [&] {
            printLatencyProfile(profileLatency(window, latencyCount));
            finish();
            if (!quit) window.close(), QCoreApplication::quit();
        });
    } else if (args.isSet("run-for")) {
        window.setStopTime(runFor);
        QObject::connect(&window, &MainWindow::batchTaken, &window, [&](double t, quint64) {
            // Paused at --run-for, or earlier at loop.duration or a divergence.
            const bool over = window.runStatus() != RunStatus::Running;
            if ((t >= runFor - 1e-9 || over) && !window.worker().running()) {
                QObject::disconnect(&window, &MainWindow::batchTaken, nullptr, nullptr);
                QTimer::singleShot(50, &window, finish);  // let a frame show the last samples
            }
        });
        window.setRunning(true);
    } else if (scripted) {
        QTimer::singleShot(200, &window, finish);
    }
    return QApplication::exec();
}

}  // namespace sa::ui
