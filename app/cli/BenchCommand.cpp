// `slidingarm bench`: the speed figures of docs/performance.md, measured in one run on this
// machine.
#include <QCommandLineParser>

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "bench/Benchmarks.h"
#include "bench/Machine.h"
#include "cli/CommandLine.h"
#include "cli/Commands.h"
#include "io/JsonWriter.h"
#include "io/ScenarioIo.h"
#include "run/ExitCodes.h"

namespace sa::cli {

namespace {

// A figure derived from the medians, with its target when it has one.
struct Derived {
    std::string key, label;
    double value;
    std::string target;  // e.g. "<= 1.3"; empty when none
    bool met;
};

// Ratios and real-time factors from the CPU-time medians (the wall clock counts the time a
// loaded machine kept the thread waiting); the compare's target is on its wall time.
std::vector<Derived> derive(const std::vector<bench::Figure>& fs, double rate) {
    std::vector<Derived> d;
    const auto* a = bench::find(fs, "floor.bullet");
    const auto* aw = bench::find(fs, "floor.bullet.world");
    const auto* b = bench::find(fs, "step.bullet");
    const auto* c = bench::find(fs, "step.analytic");
    const auto* w = bench::find(fs, "compare.wall");
    const double period = 1e9 / rate;  // ns of simulated time per control step
    if (b)
        d.push_back({"rtf.bullet", "real-time factor of (b), bullet plant",
                     period / b->value.cpu.median, "", true});
    if (c) {
        const double rtf = period / c->value.cpu.median;
        d.push_back({"rtf.analytic", "real-time factor of (c), analytic plant", rtf, ">= 5000",
                     rtf >= 5000});
    }
    if (a && b)
        d.push_back({"ratio.step_over_floor", "(b)/(a): full step over the plant's bare step",
                     b->value.cpu.median / a->value.cpu.median, "", true});
    // The target was set against the world's whole stepSimulation, the step the plant took
    // then: the full step may cost at most 30 % more than that.
    if (aw && b) {
        const double r = b->value.cpu.median / aw->value.cpu.median;
        d.push_back({"ratio.step_over_world",
                     "(b)/(a'): full step over the world's bare stepSimulation", r, "<= 1.3",
                     r <= 1.3});
    }
    if (w) {
        d.push_back({"compare.wall", "compare, wall time (s)", w->value.wall.median, "<= 1.0",
                     w->value.wall.median <= 1.0});
        d.push_back(
            {"compare.cpu", "compare, CPU time of all threads (s)", w->value.cpu.median, "", true});
    }
    return d;
}

void spreadJson(io::JsonWriter& j, const char* name, const bench::Spread& s) {
    j.key(name);
    j.beginObject();
    j.key("median");
    j.value(s.median);
    j.key("p10");
    j.value(s.p10);
    j.key("p90");
    j.value(s.p90);
    j.key("samples");
    j.value(s.samples);
    j.endObject();
}

QByteArray toJson(const bench::Machine& m, const QString& spec, bool quick,
                  const std::vector<bench::Figure>& fs, const std::vector<Derived>& ds) {
    io::JsonWriter j;
    j.beginObject();
    j.key("scenario");
    j.value(spec.toStdString());
    j.key("quick");
    j.value(quick);
    j.key("machine");
    j.beginObject();
    j.key("cpu");
    j.value(m.cpu);
    j.key("cores");
    j.value(m.cores);
    j.key("pinnedCpu");
    j.value(m.pinnedCpu);
    for (const auto& [name, load] :
         {std::pair{"loadBefore", m.loadBefore}, std::pair{"loadAfter", m.loadAfter}}) {
        j.key(name);
        j.beginArray();
        for (double v : load) j.value(v);
        j.endArray();
    }
    j.endObject();
    j.key("figures");
    j.beginArray();
    for (const bench::Figure& f : fs) {
        j.beginObject();
        j.key("key");
        j.value(f.key);
        j.key("label");
        j.value(f.label);
        j.key("unit");
        j.value(f.unit);
        spreadJson(j, "cpu", f.value.cpu);
        spreadJson(j, "wall", f.value.wall);
        j.endObject();
    }
    j.endArray();
    j.key("derived");
    j.beginArray();
    for (const Derived& d : ds) {
        j.beginObject();
        j.key("key");
        j.value(d.key);
        j.key("label");
        j.value(d.label);
        j.key("value");
        j.value(d.value);
        if (!d.target.empty()) {
            j.key("target");
            j.value(d.target);
            j.key("met");
            j.value(d.met);
        }
        j.endObject();
    }
    j.endArray();
    j.endObject();
    return j.bytes();
}

void printText(const bench::Machine& m, const QString& spec, const std::vector<bench::Figure>& fs,
               const std::vector<Derived>& ds) {
    std::printf("slidingarm bench %s: %s, %d cores, load %.2f %.2f %.2f -> %.2f %.2f %.2f\n",
                qPrintable(spec), m.cpu.c_str(), m.cores, m.loadBefore[0], m.loadBefore[1],
                m.loadBefore[2], m.loadAfter[0], m.loadAfter[1], m.loadAfter[2]);
    if (m.pinnedCpu >= 0)
        std::printf("single-thread figures pinned to CPU %d; the compare uses every CPU\n\n",
                    m.pinnedCpu);
    else
        std::printf("single-thread figures not pinned to one CPU\n\n");
    std::printf("%-22s %23s %23s  %s\n", "", "CPU time: median", "wall: median", "");
    std::printf("%-22s %23s %23s  %s\n", "figure", "[p10, p90]", "[p10, p90]", "what");
    for (const bench::Figure& f : fs) {
        const bool s = f.unit == "s";
        const auto cell = [s](const bench::Spread& v) {
            char buf[64];
            std::snprintf(buf, sizeof buf, s ? "%.3f [%.3f, %.3f] s" : "%.1f [%.1f, %.1f]",
                          v.median, v.p10, v.p90);
            return std::string(buf);
        };
        std::printf("%-22s %23s %23s  %s (n=%d)\n", f.key.c_str(), cell(f.value.cpu).c_str(),
                    cell(f.value.wall).c_str(), f.label.c_str(), f.value.cpu.samples);
    }
    std::printf("(ns per call unless marked s)\n");
    std::printf("\n");
    for (const Derived& d : ds) {
        std::string verdict;
        if (!d.target.empty())
            verdict.append("  target ").append(d.target).append(d.met ? ": met" : ": NOT met");
        std::printf("%-24s %12.4g  %s%s\n", d.key.c_str(), d.value, d.label.c_str(),
                    verdict.c_str());
    }
}

}  // namespace

int benchCommand(const QStringList& args) {
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Measures the speed of the core on this machine, in one run: (a) one bare Bullet step "
        "as the plant takes it and (a') one bare stepSimulation of Bullet's whole world, (b) "
        "one full control step on the Bullet plant, (c) the same on the "
        "analytic plant, (d) each controller's compute(), (e) each type reducer on 9 and 49 "
        "rules, and the work of a whole compare. Median and p10/p90 over timed batches after "
        "warm-up. Wall-time figures depend on the machine's load: the load average is reported."));
    p.addPositionalArgument(QStringLiteral("SCENARIO"),
                            QStringLiteral("Scenario file or :preset (default :paper-table1)."),
                            QStringLiteral("[SCENARIO]"));
    p.addOption({QStringLiteral("json"), QStringLiteral("Print JSON instead of a table.")});
    p.addOption({QStringLiteral("quick"), QStringLiteral("Fewer, shorter batches (a smoke run).")});
    p.addOption(
        {QStringLiteral("only"),
         QStringLiteral("Comma-separated groups: floor, step (or step-bullet, step-analytic), "
                        "controllers, reducers, compare (default: all)."),
         QStringLiteral("a,b,...")});
    p.addOption({QStringLiteral("cpu"),
                 QStringLiteral("Run every figure but the compare on this CPU (default: the "
                                "one the bench starts on; the CPUs of a VM can differ in speed)."),
                 QStringLiteral("N")});
    if (const auto code = parseOrExit(p, args, "bench")) return *code;
    if (p.positionalArguments().size() > 1) {
        printError(QStringLiteral("bench: expects at most one SCENARIO"));
        return kExitBadInput;
    }
    const QString spec = p.positionalArguments().isEmpty() ? QStringLiteral(":paper-table1")
                                                           : p.positionalArguments().front();
    bench::Options o;
    o.quick = p.isSet(QStringLiteral("quick"));
    if (p.isSet(QStringLiteral("only"))) {
        for (const QString& g : p.value(QStringLiteral("only")).split(',')) {
            const std::string name = g.trimmed().toStdString();
            static const std::vector<std::string> kGroups{
                "floor",       "step",     "step-bullet", "step-analytic",
                "controllers", "reducers", "compare"};
            if (std::find(kGroups.begin(), kGroups.end(), name) == kGroups.end()) {
                printError(QStringLiteral("command line: --only: unknown group \"%1\"").arg(g));
                return kExitBadInput;
            }
            o.only.push_back(name);
        }
    }
    if (p.isSet(QStringLiteral("cpu"))) {
        bool ok = false;
        o.cpu = p.value(QStringLiteral("cpu")).toInt(&ok);
        if (!ok || o.cpu < 0) {
            printError(
                QStringLiteral("command line: --cpu = \"%1\": must be a CPU number, 0 or more")
                    .arg(p.value(QStringLiteral("cpu"))));
            return kExitBadInput;
        }
    }
    io::ScenarioFile file;
    try {
        file = io::loadScenario(spec);
    } catch (const io::ScenarioError& e) {
        printError(QString::fromStdString(e.what()));
        return kExitBadInput;
    }
    if (file.scenario.plant.kind != PlantKind::Bullet && o.wants("floor")) {
        printError(QStringLiteral("bench: the floor (a) needs a scenario with the bullet plant"));
        return kExitBadInput;
    }

    bench::Machine m = bench::describeMachine();
    std::vector<bench::Figure> fs;
    try {
        fs = bench::runBenchmarks(file.scenario, o, &m.pinnedCpu);
    } catch (const std::invalid_argument& e) {
        printError(QStringLiteral("command line: %1").arg(QString::fromStdString(e.what())));
        return kExitBadInput;
    }
    m.loadAfter = bench::loadAverage();
    const std::vector<Derived> ds = derive(fs, file.scenario.loop.rate);
    if (p.isSet(QStringLiteral("json"))) {
        const QByteArray json = toJson(m, spec, o.quick, fs, ds);
        std::fwrite(json.constData(), 1, static_cast<std::size_t>(json.size()), stdout);
    } else {
        printText(m, spec, fs, ds);
    }
    return kExitOk;
}

}  // namespace sa::cli
