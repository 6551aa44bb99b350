#include "window/GuiOptions.h"

#include <QRegularExpression>

#include <algorithm>
#include <cmath>

#include "io/OptionText.h"
#include "params/Number.h"
#include "params/Param.h"
#include "run/RunSet.h"
#include "sim/FieldPath.h"
#include "sim/FieldValue.h"
#include "sim/LiveSettings.h"
#include "sim/Scenario.h"
#include "tools/Lessons.h"

namespace sa::ui {

namespace {

// --run-for takes what loop.duration takes: beyond it the run has ended anyway.
Range durationRange() {
    for (const auto& f : LoopParams::fields())
        if (f.info.name == "duration") return f.info.range;
    return {.min = 0.0, .max = 86400.0, .minOpen = true};
}

QString inRange(const Range& r) {
    return QStringLiteral("must be a number in ") + QString::fromStdString(r.describe());
}

// The value of --name read as a number within r; false (and *error) when it is not.
bool readNumber(const QCommandLineParser& p, const QString& name, const Range& r, double& out,
                QString* error) {
    if (!p.isSet(name)) return true;
    bool ok = false;
    const double v = p.value(name).toDouble(&ok);
    if (!ok || !r.contains(v)) {
        *error = io::optionError("--" + name, p.value(name), inRange(r));
        return false;
    }
    out = v;
    return true;
}

// --compare a,b,c: every name a law, at most 8 of them, none twice.
bool readCompare(const QCommandLineParser& p, std::vector<ControllerKind>& out, QString* error) {
    if (!p.isSet("compare")) return true;
    const QString v = p.value("compare");
    for (const QString& name : v.split(',')) {
        ControllerKind k{};
        if (!parseController(name.trimmed().toStdString(), k)) {
            QString names;
            for (std::string_view n : controllerNames())
                names += (names.isEmpty() ? "" : ", ") + QString::fromUtf8(n.data(), n.size());
            *error = io::optionError(
                "--compare", v,
                "must list laws among " + names + "; \"" + name + "\" is none of them");
            return false;
        }
        if (std::find(out.begin(), out.end(), k) != out.end()) {
            *error = io::optionError("--compare", v, "names " + name.trimmed() + " twice");
            return false;
        }
        out.push_back(k);
    }
    if (out.size() > 8) {
        *error = io::optionError("--compare", v, "must list at most 8 laws");
        return false;
    }
    return true;
}

// --set FIELD=VALUE (repeatable): a numeric field of the scenario and a number in its range.
bool readSets(const QCommandLineParser& p, std::vector<std::pair<std::string, double>>& out,
              QString* error) {
    FieldsNamed named;
    for (const QString& v : p.values("set")) {
        const qsizetype eq = v.indexOf('=');
        const std::string path = v.left(eq).trimmed().toStdString();
        FieldLookup kind{};
        const std::optional<ScenarioField> f =
            eq > 0 ? findScenarioField(path, &kind) : std::nullopt;
        if (!f) {
            *error = io::optionError(
                "--set", v,
                eq <= 0 ? QStringLiteral("must be FIELD=VALUE, e.g. reaching.k01=10")
                : kind == FieldLookup::Choice
                    ? QStringLiteral("%1 is a choice, not a number")
                          .arg(QString::fromStdString(path))
                    : QStringLiteral("%1 names no numeric field of a scenario")
                          .arg(QString::fromStdString(path)));
            return false;
        }
        std::string why;  // the file's rules: in range, whole numbers, true/false switches
        const std::optional<double> x = parseFieldValue(*f, v.mid(eq + 1).toStdString(), &why);
        if (!x) {
            *error = io::optionError("--set", v, QString::fromStdString(why));
            return false;
        }
        if (!named.add(path)) {
            *error = io::optionError("--set", v, QString::fromStdString(path) + " is set twice");
            return false;
        }
        out.emplace_back(path, *x);
    }
    return true;
}

// The --set changes of a branch, which goes on from the run's state at --branch-at:
// each must act mid-run, and loop.duration must leave the branch some of it.
bool checkBranchSets(const QCommandLineParser& p, const GuiOptions& o, QString* error) {
    const QStringList texts = p.values("set");
    for (std::size_t i = 0; i < o.sets.size(); ++i) {
        const auto& [path, v] = o.sets[i];
        const QString name = QString::fromStdString(path);
        QString why;
        if (!actsLive(*findScenarioField(path)))
            why = name +
                  " acts only from a run's start (at a reset); the branch goes on from "
                  "the run's state at --branch-at";
        else if (path == "loop.duration" && !(v > o.branchAt))
            why = QStringLiteral("%1 must exceed --branch-at = %2 s, where the branch starts")
                      .arg(name, QString::fromStdString(number(o.branchAt)));
        if (!why.isEmpty()) {
            *error = io::optionError("--set", texts[qsizetype(i)], why);
            return false;
        }
    }
    return true;
}

}  // namespace

bool GuiOptions::scripted() const {
    return runFor > 0.0 || !screenshot.isEmpty() || quit || profiling() || !record.isEmpty() ||
           !exportCharts.isEmpty();
}

void describeGuiOptions(QCommandLineParser& p) {
    p.setApplicationDescription("The interactive window: watch the arm, change gains live.");
    p.addHelpOption();
    p.addOptions({
        {"scenario", "Scenario file, or :preset (e.g. :paper-sine).", "F|:preset"},
        {"run-for",
         "Run until this simulated time, then pause; before a profile, run there as fast as "
         "possible, then profile.",
         "SECONDS"},
        {"screenshot", "After --run-for (or at once), save the window as PNG, SVG or PDF.",
         "FILE.png"},
        {"quit", "Exit after the screenshot or profile."},
        {"speed", "Sim time per wall time, 0.1 to 10; 0 for as fast as possible.", "X", "1"},
        {"profile-frames", "Run at the speed for this wall time and print frame times.", "SECONDS"},
        {"profile-latency",
         "Change a gain this many times while running and print the latency "
         "to the applied torque.",
         "COUNT"},
        {"profile-catch-up",
         "While running, add this many runs one after another (Compare with..., the laws in "
         "turn) and print the wall time each takes to catch up with the others.",
         "COUNT"},
        {"time-window", "The charts' time window, 0.5 to 60 s.", "SECONDS"},
        {"duration", "Overrides loop.duration of the scenario, in seconds.", "S"},
        {"fresh", "Ignore the settings and layout saved last time, and keep them as they are."},
        {"presentation", "Open in presentation mode (F11): full screen, larger text."},
        {"compare",
         "Runs these laws side by side on the scenario (at most 8, 7 with --branch-at), e.g. "
         "nftsmc-t2,smc,fsmc.",
         "a,b,..."},
        {"branch-at",
         "With --run-for: at this sim time (the nearest control step), branches the first run "
         "(its exact state) with the --set changes; both go on to --run-for.",
         "SECONDS"},
        {"set", "A changed setting of the branch, e.g. reaching.k01=10 (repeatable).",
         "FIELD=VALUE"},
        {"lesson",
         "Opens a lesson of Help > Lessons: chattering, boundary-layer, fuzzy-model, "
         "robustness, finite-time, noise or actuator-lag.",
         "KEY"},
        {"size",
         "The window's size, e.g. 1600x960 (offscreen, the screen is 800x600); "
         "never below its minimum.",
         "WxH"},
    });
    p.addOptions(figureOptions());
}

std::optional<GuiOptions> parseGuiOptions(const QStringList& args, QString* error) {
    QCommandLineParser p;
    describeGuiOptions(p);
    if (!p.parse(args)) {
        *error = p.errorText() + " (see slidingarm gui --help)";
        return std::nullopt;
    }
    if (*error = io::repeatedOrEmptyOption(p, {QStringLiteral("set")}); !error->isEmpty())
        return std::nullopt;
    if (!p.positionalArguments().isEmpty()) {
        *error = io::optionError(QStringLiteral("argument"), p.positionalArguments().front(),
                                 QStringLiteral("gui takes no arguments; a scenario is given "
                                                "with --scenario"));
        return std::nullopt;
    }
    GuiOptions o;
    o.scenario = p.value("scenario");
    o.quit = p.isSet("quit");
    o.fresh = p.isSet("fresh");
    o.presentation = p.isSet("presentation");
    if (p.isSet("size")) {
        static const QRegularExpression form(QStringLiteral("^([0-9]{1,5})x([0-9]{1,5})$"));
        const QRegularExpressionMatch m = form.match(p.value("size"));
        const int w = m.hasMatch() ? m.captured(1).toInt() : 0;
        const int h = m.hasMatch() ? m.captured(2).toInt() : 0;
        if (w < 320 || w > 7680 || h < 240 || h > 4320) {
            *error = io::optionError("--size", p.value("size"),
                                     "must be WIDTHxHEIGHT with 320 <= WIDTH <= 7680 and "
                                     "240 <= HEIGHT <= 4320");
            return std::nullopt;
        }
        o.size = QSize(w, h);
    }
    double latency = 0.0, catchUps = 0.0;
    if (!readNumber(p, "run-for", durationRange(), o.runFor, error) ||
        !readNumber(p, "duration", durationRange(), o.duration, error) ||
        !readNumber(p, "profile-frames", {.min = 0.0, .max = 3600.0, .minOpen = true},
                    o.profileSeconds, error) ||
        !readNumber(p, "time-window", {.min = 0.5, .max = 60.0}, o.timeWindow, error) ||
        !readNumber(p, "profile-latency", {.min = 1.0, .max = 100000.0}, latency, error) ||
        !readNumber(p, "profile-catch-up", {.min = 1.0, .max = 1000.0}, catchUps, error))
        return std::nullopt;
    for (const auto& [name, v] :
         {std::pair{"profile-latency", latency}, {"profile-catch-up", catchUps}})
        if (v != std::floor(v)) {
            *error = io::optionError(QStringLiteral("--") + name, p.value(name),
                                     "must be a whole number");
            return std::nullopt;
        }
    o.latencyCount = static_cast<int>(latency);
    o.catchUpCount = static_cast<int>(catchUps);
    // Each profile times the window alone: two would time each other.
    QString first;
    for (const char* name : {"profile-frames", "profile-latency", "profile-catch-up"}) {
        if (!p.isSet(name)) continue;
        if (first.isEmpty()) {
            first = name;
            continue;
        }
        *error = io::optionError(QStringLiteral("--") + name, p.value(name),
                                 "one profile at a time (--" + first + " is given)");
        return std::nullopt;
    }
    if (!readCompare(p, o.compare, error) || !readSets(p, o.sets, error)) return std::nullopt;
    if (p.isSet("branch-at")) {
        if (!readNumber(p, "branch-at", durationRange(), o.branchAt, error)) return std::nullopt;
        if (o.profiling()) {
            *error =
                io::optionError("--branch-at", p.value("branch-at"), "a profile runs no branch");
            return std::nullopt;
        }
        if (!(o.branchAt < o.runFor)) {
            *error = io::optionError("--branch-at", p.value("branch-at"),
                                     "must come before --run-for, which it needs");
            return std::nullopt;
        }
        if (o.compare.size() >= RunSet::kMaxRuns) {
            *error = io::optionError(
                "--branch-at", p.value("branch-at"),
                QStringLiteral("--compare gives %1 runs, the most the window holds side by "
                               "side; a branch needs room for one more")
                    .arg(o.compare.size()));
            return std::nullopt;
        }
        if (!checkBranchSets(p, o, error)) return std::nullopt;
    } else if (!o.sets.empty()) {
        *error = io::optionError("--set", p.values("set").front(),
                                 "changes a branch: give --branch-at too");
        return std::nullopt;
    }
    if (p.isSet("lesson")) {
        const QString key = p.value("lesson");
        const Lesson* l = findLesson(key);
        QStringList keys;
        for (const Lesson& each : lessons()) keys << each.key;
        if (!l) {
            *error = io::optionError("--lesson", key, "must be one of " + keys.join(", "));
            return std::nullopt;
        }
        if (p.isSet("scenario") || p.isSet("compare") || p.isSet("branch-at")) {
            *error = io::optionError("--lesson", key,
                                     "sets up its own runs: give it without --scenario, "
                                     "--compare and --branch-at");
            return std::nullopt;
        }
        o.lesson = int(l - lessons().data());
    }
    if (!readScreenshotOption(p, o, error) || !readRecordOptions(p, o.runFor, o, error) ||
        !readExportOptions(p, o, error))
        return std::nullopt;
    bool ok = false;
    o.speed = p.value("speed").toDouble(&ok);
    if (!ok || !(o.speed == 0.0 || (o.speed >= 0.1 && o.speed <= 10.0))) {
        *error = io::optionError("--speed", p.value("speed"), "must be 0 or lie in [0.1, 10]");
        return std::nullopt;
    }
    return o;
}

}  // namespace sa::ui
