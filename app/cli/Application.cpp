// The Qt application object and the top-level usage.
#include <QApplication>
#include <QCoreApplication>

#include <cstdio>
#include <cstring>

#include "cli/Commands.h"

namespace sa::cli {

std::unique_ptr<QCoreApplication> makeApplication(int& argc, char** argv) {
    bool plots = false;
    // `run --plots` and `sweep --plots` draw with Qt Charts and QPainter, and `study` its
    // front with QPainter, which need a QApplication; every other command starts without
    // widgets or a display. A process has
    // one application object, made before the command parses its options (its parser reads
    // the application's arguments), so the kind is chosen here by a look at argv.
    if (argc > 1 && (std::strcmp(argv[1], "run") == 0 || std::strcmp(argv[1], "sweep") == 0))
        for (int i = 2; i < argc; ++i)
            plots = plots || std::strcmp(argv[i], "--plots") == 0 ||
                    std::strncmp(argv[i], "--plots=", 8) == 0;
    plots = plots || (argc > 1 && std::strcmp(argv[1], "study") == 0);
    std::unique_ptr<QCoreApplication> app;
    if (plots) {
        // Charts are drawn offscreen; a headless machine has no display to open.
        if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
        app = std::make_unique<QApplication>(argc, argv);  // Qt Charts draws with widgets
    } else {
        app = std::make_unique<QCoreApplication>(argc, argv);
    }
    QCoreApplication::setApplicationName(QStringLiteral("slidingarm"));
    QCoreApplication::setApplicationVersion(QStringLiteral(SLIDINGARM_VERSION));
    return app;
}

void printUsage(bool toStderr) {
    std::fprintf(
        toStderr ? stderr : stdout,
        "slidingarm %s: NFTSMC of a two-link arm (type-2 fuzzy), and its rivals\n"
        "\n"
        "Usage:\n"
        "  slidingarm [gui [options]]          the window\n"
        "  slidingarm run SCENARIO [options]   one run: trajectory.csv, metrics.json\n"
        "  slidingarm compare SCENARIO [opts]  every controller: a Table I-style table\n"
        "  slidingarm sweep SCENARIO --vary F=A:B:N  robustness maps over a grid or draws\n"
        "  slidingarm tune SCENARIO --budget B every controller tuned alike: a fair table\n"
        "  slidingarm study SCENARIO [options] the whole protocol: seeds, envelope,\n"
        "                                      validation, paired tests, fronts, verdict\n"
        "  slidingarm bench [options]          speed figures on this machine (bench.json)\n"
        "  slidingarm presets                  the shipped scenarios (:name)\n"
        "  slidingarm schema                   the JSON Schema of scenario files\n"
        "  slidingarm --version | --help\n"
        "\n"
        "SCENARIO is a JSON file or :preset, e.g. slidingarm run :paper-sine.\n"
        "slidingarm COMMAND --help describes each command.\n"
        "Exit codes: 0 ok, 1 output not written, 2 bad input, 3 diverged,\n"
        "4 (tune, study) a budget no evaluated point met.\n",
        SLIDINGARM_VERSION);
}

}  // namespace sa::cli
