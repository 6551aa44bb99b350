#include "cli/CommandLine.h"

#include <QDir>
#include <QRegularExpression>

#include <cstdio>

#include "cli/ExitCodes.h"

namespace sa::cli {

namespace {
const QString kDurationOption = QStringLiteral("duration");
const QString kPlantOption = QStringLiteral("plant");
const QString kControllerOption = QStringLiteral("controller");

// isSet() warns about options a subcommand does not define; compare has no --controller.
bool given(const QCommandLineParser& p, const QString& name) {
    return p.optionNames().contains(name);
}
}  // namespace

QString controllerList() {
    return QString::fromStdString(joinOptions(controllerNames()));
}

void printError(const QString& message) {
    std::fprintf(stderr, "slidingarm: %s\n", qPrintable(message));
}

std::optional<int> parseOrExit(QCommandLineParser& p, const QStringList& args, const char* name) {
    const QCommandLineOption help({QStringLiteral("h"), QStringLiteral("help")},
                                  QStringLiteral("Shows this help."));
    const QCommandLineOption version(QStringLiteral("version"),
                                     QStringLiteral("Shows the version."));
    p.addOption(help);
    p.addOption(version);
    if (!p.parse(args)) {
        printError(QStringLiteral("%1: %2 (see slidingarm %1 --help)")
                       .arg(QString::fromUtf8(name), p.errorText()));
        return kExitBadInput;
    }
    if (p.isSet(help)) {
        // Qt writes the executable's path in the usage line; show the command as typed.
        QString text = p.helpText();
        text.replace(QRegularExpression(QStringLiteral("^Usage: \\S+")),
                     QStringLiteral("Usage: slidingarm ") + QString::fromUtf8(name));
        std::fputs(qPrintable(text), stdout);
        return kExitOk;
    }
    if (p.isSet(version)) {
        std::printf("slidingarm %s\n", SLIDINGARM_VERSION);
        return kExitOk;
    }
    return std::nullopt;
}

void addScenarioOptions(QCommandLineParser& p, bool withController) {
    p.addOption({kPlantOption,
                 QStringLiteral("Overrides plant.kind: bullet, analytic or paper (the paper's "
                                "printed equations)."),
                 QStringLiteral("KIND")});
    if (withController)
        p.addOption({kControllerOption,
                     QStringLiteral("Overrides controller.kind: %1.").arg(controllerList()),
                     QStringLiteral("NAME")});
    p.addOption({kDurationOption, QStringLiteral("Overrides loop.duration, in seconds."),
                 QStringLiteral("S")});
}

io::ScenarioFile loadWithOverrides(const QString& spec, const QCommandLineParser& p) {
    io::ScenarioFile f = io::loadScenario(spec);
    Scenario& s = f.scenario;
    const QString cmdline = QStringLiteral("command line");
    if (given(p, kPlantOption)) {
        const std::string v = p.value(kPlantOption).toStdString();
        if (!parsePlantKind(v, s.plant.kind))
            throw io::ScenarioError(cmdline, "--plant",
                                    "--plant " + v + ": must be bullet, analytic or paper");
    }
    if (given(p, kControllerOption)) {
        const std::string v = p.value(kControllerOption).toStdString();
        if (!parseController(v, s.control.controller.kind))
            throw io::ScenarioError(
                cmdline, "--controller",
                "--controller " + v + ": must be one of " + joinOptions(controllerNames()));
    }
    if (given(p, kDurationOption)) {
        bool ok = false;
        const double d = p.value(kDurationOption).toDouble(&ok);
        if (!ok)
            throw io::ScenarioError(cmdline, "--duration",
                                    "--duration " + p.value(kDurationOption).toStdString() +
                                        ": must be a number of seconds");
        s.loop.duration = d;
    }
    try {
        validate(s);  // the overrides obey the same tables and rules as the file
    } catch (const ValidationError& e) {
        throw io::ScenarioError(spec + QStringLiteral(" with options"), e.field(), e.what());
    }
    return f;
}

QString outputDirectory(const QCommandLineParser& p, const QString& spec) {
    if (p.isSet(QStringLiteral("out"))) return p.value(QStringLiteral("out"));
    return QDir(QStringLiteral("slidingarm-out")).filePath(io::scenarioName(spec));
}

std::string metricsHeader(int labelWidth) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "%-*s %5s %12s %12s %10s %13s %12s %12s", labelWidth,
                  "controller", "joint", "RMS e [rad]", "max|e| late", "settle [s]",
                  "chatter[Nm/s]", "max|tau|[Nm]", "int tau^2");
    return buf;
}

std::string metricsRow(const std::string& label, int labelWidth, int joint, const JointMetrics& m) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "%-*s %5d %12.5f %12.5f %10.3f %13.5g %12.5g %12.5g", labelWidth,
                  label.c_str(), joint, m.rmsError, m.maxErrorAfter, m.settlingTime, m.chattering,
                  m.maxTorque, m.torqueEnergy);
    return buf;
}

}  // namespace sa::cli
