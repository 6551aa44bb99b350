#include "cli/CommandLine.h"

#include <QDir>
#include <QRegularExpression>

#include <algorithm>
#include <cstdio>

#include "run/ExitCodes.h"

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

bool refuseOption(const QString& name, const QString& value, const QString& why) {
    printError(QStringLiteral("command line: ") + optionError("--" + name, value, why));
    return false;
}

bool readWholeNumber(const QCommandLineParser& p, const QString& name, qulonglong lo, qulonglong hi,
                     qulonglong& out) {
    if (!p.isSet(name)) return true;
    bool ok = false;
    const qulonglong v = p.value(name).toULongLong(&ok);
    if (!ok || v < lo || v > hi)
        return refuseOption(name, p.value(name),
                            QStringLiteral("must be a whole number in [%1, %2]").arg(lo).arg(hi));
    out = v;
    return true;
}

bool readJobs(const QCommandLineParser& p, std::size_t& jobs) {
    qulonglong j = jobs;
    if (!readWholeNumber(p, QStringLiteral("jobs"), 0, 1024, j)) return false;
    jobs = static_cast<std::size_t>(j);
    return true;
}

bool readControllers(const QCommandLineParser& p, std::vector<ControllerKind>& kinds) {
    const QString option = QStringLiteral("controllers");
    kinds.assign(allControllers().begin(), allControllers().end());
    if (!given(p, option) || p.value(option).trimmed() == QStringLiteral("all")) return true;
    kinds.clear();
    for (const QString& name : p.value(option).split(',')) {
        ControllerKind k{};
        if (!parseController(name.trimmed().toStdString(), k)) {
            printError(
                QStringLiteral("command line: ") +
                optionError(QStringLiteral("--controllers"), p.value(option),
                            QStringLiteral("unknown controller %1; one of %2, or all")
                                .arg(QString::fromStdString(shownValue(name)), controllerList())));
            return false;
        }
        if (std::find(kinds.begin(), kinds.end(), k) == kinds.end()) kinds.push_back(k);
    }
    return true;
}

void printError(const QString& message) {
    std::fprintf(stderr, "slidingarm: %s\n", qPrintable(message));
}

std::optional<int> parseOrExit(QCommandLineParser& p, const QStringList& args, const char* name,
                               const QStringList& repeatable) {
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
    if (const QString error = io::repeatedOrEmptyOption(p, repeatable); !error.isEmpty()) {
        printError(QStringLiteral("%1: %2 (see slidingarm %1 --help)")
                       .arg(QString::fromUtf8(name), error));
        return kExitBadInput;
    }
    for (const QString& a : p.positionalArguments())
        if (a.trimmed().isEmpty()) {
            printError(
                QStringLiteral("%1: SCENARIO = %2: must name a file or a :preset")
                    .arg(QString::fromUtf8(name), QString::fromStdString(io::shownValue(a))));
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
        const QString v = p.value(kPlantOption);
        if (!parsePlantKind(v.toStdString(), s.plant.kind))
            throw io::ScenarioError(cmdline, "--plant",
                                    optionError(QStringLiteral("--plant"), v,
                                                QStringLiteral("must be bullet, analytic or paper"))
                                        .toStdString());
    }
    if (given(p, kControllerOption)) {
        const QString v = p.value(kControllerOption);
        if (!parseController(v.toStdString(), s.control.controller.kind)) {
            throw io::ScenarioError(
                cmdline, "--controller",
                optionError(QStringLiteral("--controller"), v,
                            QStringLiteral("must be one of ") + controllerList())
                    .toStdString());
        }
    }
    if (given(p, kDurationOption)) {
        bool ok = false;
        const double d = p.value(kDurationOption).toDouble(&ok);
        if (!ok)
            throw io::ScenarioError(
                cmdline, "--duration",
                optionError(QStringLiteral("--duration"), p.value(kDurationOption),
                            QStringLiteral("must be a number of seconds"))
                    .toStdString());
        s.loop.duration = d;
    }
    try {
        validate(s);  // the overrides obey the same tables and rules as the file
    } catch (const ValidationError& e) {
        throw io::ScenarioError(
            QString::fromStdString(shownValue(spec)) + QStringLiteral(" with options"), e.field(),
            e.what());
    }
    return f;
}

void addScenarioAndOut(QCommandLineParser& p, const QString& presetHint) {
    p.addPositionalArgument(QStringLiteral("SCENARIO"),
                            QStringLiteral("Scenario file, or :preset (%1).").arg(presetHint));
    p.addOption({QStringLiteral("out"),
                 QStringLiteral("Output directory (default: ./slidingarm-out/<scenario name>)."),
                 QStringLiteral("DIR")});
}

void addControllersOption(QCommandLineParser& p) {
    p.addOption(
        {QStringLiteral("controllers"),
         QStringLiteral("Comma-separated controllers, or all (default): %1.").arg(controllerList()),
         QStringLiteral("a,b,...|all")});
}

QString outputDirectory(const QCommandLineParser& p, const QString& spec) {
    if (p.isSet(QStringLiteral("out"))) return p.value(QStringLiteral("out"));
    return QDir(QStringLiteral("slidingarm-out")).filePath(io::scenarioName(spec));
}

std::string metricsHeader(int labelWidth) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "%-*s %5s %12s %12s %12s %10s %13s %12s %12s", labelWidth,
                  "controller", "joint", "RMS e [rad]", "steady RMS", "max|e| late", "settle [s]",
                  "chatter[Nm/s]", "max|tau|[Nm]", "int tau^2");
    return buf;
}

std::string metricsRow(const std::string& label, int labelWidth, int joint, const JointMetrics& m) {
    // A missing figure shows as n/a (the summary says why), never as 0.
    char late[32] = "n/a", settle[32] = "n/a", steady[32] = "n/a";
    if (m.maxErrorAfter) std::snprintf(late, sizeof late, "%.5f", *m.maxErrorAfter);
    if (m.settlingTime) std::snprintf(settle, sizeof settle, "%.3f", *m.settlingTime);
    if (m.steadyRms) std::snprintf(steady, sizeof steady, "%.4e", *m.steadyRms);
    char buf[256];
    std::snprintf(buf, sizeof buf, "%-*s %5d %12.5f %12s %12s %10s %13.5g %12.5g %12.5g",
                  labelWidth, label.c_str(), joint, m.rmsError, steady, late, settle, m.chattering,
                  m.maxTorque, m.torqueEnergy);
    return buf;
}

}  // namespace sa::cli
