// The command line as a user runs it: the built `slidingarm` through QProcess.
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <dirent.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "RunProgram.h"
#include "ScenarioCompare.h"
#include "Tolerance.h"
#include "io/ScenarioIo.h"
#include "sim/Metrics.h"

namespace {

// The CSV as columns of numbers, by header name.
struct Csv {
    QStringList header;
    std::vector<std::vector<double>> rows;
    [[nodiscard]] std::vector<double> column(const QString& name) const {
        const auto i = header.indexOf(name);
        std::vector<double> c;
        for (const auto& r : rows) c.push_back(r.at(i));
        return c;
    }
};

Csv readCsv(const QString& path) {
    Csv csv;
    const QList<QByteArray> lines = readAll(path).split('\n');
    csv.header = QString::fromUtf8(lines.value(0)).split(',');
    for (qsizetype i = 1; i < lines.size(); ++i) {
        if (lines[i].isEmpty()) continue;
        std::vector<double> row;
        for (const QByteArray& cell : lines[i].split(',')) row.push_back(cell.toDouble());
        csv.rows.push_back(row);
    }
    return csv;
}

const QStringList kPromised =
    QStringLiteral("t,q1,q2,dq1,dq2,qd1,qd2,e1,e2,tau1,tau2,s1,s2").split(',');

}  // namespace

class TestCli : public QObject {
    Q_OBJECT
  private slots:
    void guiHelpNeedsNoDisplay() {
        // `slidingarm gui --help` on a machine without a display (no X, no offscreen).
        QProcess p;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.remove("DISPLAY");
        env.remove("WAYLAND_DISPLAY");
        env.remove("QT_QPA_PLATFORM");
        p.setProcessEnvironment(env);
        p.start(QStringLiteral(SLIDINGARM_EXE), {"gui", "--help"});
        QVERIFY(p.waitForFinished(60'000));
        QCOMPARE(p.exitStatus(), QProcess::NormalExit);
        QCOMPARE(p.exitCode(), 0);
        QVERIFY(QString::fromUtf8(p.readAllStandardOutput()).contains("--screenshot"));
    }
    void versionAndHelp() {
        const Result v = slidingarm({"--version"});
        QCOMPARE(v.code, 0);
        QCOMPARE(v.out.trimmed(), QStringLiteral("slidingarm " SLIDINGARM_VERSION));
        for (const char* cmd : {"run", "compare", "presets", "schema"}) {
            const Result h = slidingarm({cmd, "--help"});
            QCOMPARE(h.code, 0);
            QVERIFY2(h.out.startsWith(QStringLiteral("Usage: slidingarm ") + cmd),
                     qPrintable(h.out));
            QCOMPARE(slidingarm({cmd, "--version"}).out.trimmed(),
                     QStringLiteral("slidingarm " SLIDINGARM_VERSION));
        }
        QVERIFY(slidingarm({"run", "--help"}).out.contains("slidingarm-out/<scenario"));
        QCOMPARE(slidingarm({"--help"}).code, 0);
        QCOMPARE(slidingarm({"frobnicate"}).code, 2);
    }

    void presetsAreListed() {
        const Result r = slidingarm({"presets"});
        QCOMPARE(r.code, 0);
        for (const char* name : {":lab-arm ", ":paper-sine ", ":paper-square ", ":paper-table1 "})
            QVERIFY2(r.out.contains(name), qPrintable(r.out));
        QCOMPARE(r.out.count('\n'), 4);
    }

    void shippedSchemaIsTheGeneratedOne() {
        const Result r = slidingarm({"schema"});
        QCOMPARE(r.code, 0);
        const QByteArray shipped = readAll(SLIDINGARM_SCHEMA_FILE);
        QVERIFY2(!shipped.isEmpty(), SLIDINGARM_SCHEMA_FILE);
        // Regenerate with: slidingarm schema > resources/scenario.schema.json
        QVERIFY2(r.out.toUtf8() == shipped, "resources/scenario.schema.json is stale");
        QVERIFY(QJsonDocument::fromJson(shipped).isObject());
    }

    void runWritesWhatItPromises_data() {
        QTest::addColumn<QString>("preset");
        for (const char* p : {":paper-sine", ":paper-square", ":paper-table1", ":lab-arm"})
            QTest::newRow(p) << p;
    }
    void runWritesWhatItPromises() {
        QFETCH(QString, preset);
        QTemporaryDir dir;
        const Result r = slidingarm({"run", preset, "--duration", "0.25", "--out", dir.path()});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY(r.out.contains("finished"));

        const Csv csv = readCsv(dir.filePath("trajectory.csv"));
        QCOMPARE(csv.header.mid(0, kPromised.size()), kPromised);
        const QJsonObject m = readJson(dir.filePath("metrics.json"));
        const QJsonObject sc = m["scenario"].toObject();
        const double rate = sc["loop"].toObject()["rate"].toDouble();
        const long steps = std::lround(0.25 * rate);
        QCOMPARE(long(csv.rows.size()), steps);
        QCOMPARE(m["steps"].toInteger(), qint64(steps));
        QCOMPARE(m["totalSteps"].toInteger(), qint64(steps));
        QCOMPARE(m["status"].toString(), QString("finished"));
        const auto t = csv.column("t");
        for (std::size_t k = 0; k < t.size(); ++k) SA_COMPARE_NEAR(t[k], k / rate, 1e-12);

        // The scenario as run is a complete scenario file: the preset with the override.
        sa::Scenario expected = sa::io::loadScenario(preset).scenario;
        expected.loop.duration = 0.25;
        const sa::Scenario asRun =
            sa::io::parseScenario(QJsonDocument(sc).toJson(), "metrics.json").scenario;
        QCOMPARE(QString::fromStdString(sa::test::firstDifference(asRun, expected)), QString());
        QCOMPARE(m["controller"].toString(), QString("nftsmc-t2"));
        QCOMPARE(m["finiteTimeBound"].toObject()["joints"].toArray().size(), 2);
    }

    void metricsMatchTheCsv() {
        // A recomputation of every metric from the CSV, by the definitions in
        // core/sim/Metrics.h; a window and a band that the short run crosses.
        QTemporaryDir dir;
        const QString file = writeScenario(
            dir, "m.json",
            R"({"loop": {"duration": 0.6, "settleWindow": 0.3, "settleTolerance": 0.05},
                "actuator": {"timeConstant": 0.003}, "sensor": {"noise": 0.001}})");
        const Result r = slidingarm({"run", file, "--out", dir.path()});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const Csv csv = readCsv(dir.filePath("trajectory.csv"));
        const QJsonObject m = readJson(dir.filePath("metrics.json"));
        const double dt = 1.0 / 1000.0;
        const auto t = csv.column("t");
        const std::size_t n = t.size();
        QCOMPARE(n, std::size_t(600));
        for (int j = 1; j <= 2; ++j) {
            const auto e = csv.column(QString("e%1").arg(j));
            // The effort figures are of the torque that reached the arm, after the drive's lag;
            // the errors are the true ones (e, not the noisy reading).
            const auto tau = csv.column(QString("tauapplied%1").arg(j));
            const auto commanded = csv.column(QString("tau%1").arg(j));
            const auto q = csv.column(QString("q%1").arg(j));
            const auto measured = csv.column(QString("qmeas%1").arg(j));
            QVERIFY(tau[5] != commanded[5] && q[5] != measured[5]);
            double sumE2 = 0, maxLate = 0, settle = 0, energy = 0, tv = 0, maxTau = 0;
            double steadyE2 = 0, iae = 0;
            std::size_t steadyN = 0;
            for (std::size_t k = 0; k < n; ++k) {
                sumE2 += e[k] * e[k];
                iae += std::abs(e[k]) * dt;
                if (t[k] >= 0.3) {
                    steadyE2 += e[k] * e[k];
                    ++steadyN;
                }
                if (t[k] >= 0.3) maxLate = std::max(maxLate, std::abs(e[k]));
                if (std::abs(e[k]) > 0.05) settle = t[k];
                energy += tau[k] * tau[k] * dt;
                if (k > 0) tv += std::abs(tau[k] - tau[k - 1]);
                maxTau = std::max(maxTau, std::abs(tau[k]));
            }
            const QJsonObject jm = m["joints"].toArray()[j - 1].toObject();
            QCOMPARE(jm["joint"].toInt(), j);
            SA_COMPARE_NEAR(jm["rmsError"].toDouble(), std::sqrt(sumE2 / n), 1e-12);
            SA_COMPARE_NEAR(jm["maxErrorAfter"].toDouble(), maxLate, 1e-15);
            SA_COMPARE_NEAR(jm["settlingTime"].toDouble(), settle, 1e-15);
            SA_COMPARE_NEAR(jm["torqueEnergy"].toDouble(), energy, 1e-9 * energy);
            SA_COMPARE_NEAR(jm["chattering"].toDouble(), tv / (n * dt), 1e-9 * tv / (n * dt));
            SA_COMPARE_NEAR(jm["maxTorque"].toDouble(), maxTau, 1e-15);
            QCOMPARE(steadyN, std::size_t(300));
            SA_COMPARE_NEAR(jm["steadyRms"].toDouble(), std::sqrt(steadyE2 / steadyN), 1e-12);
            SA_COMPARE_NEAR(jm["iae"].toDouble(), iae, 1e-12);
            QVERIFY(maxLate > 0 && maxTau > 0 && tv > 0);
        }
        // Every figure of the metric table, with its unit as the table spells it.
        const QJsonObject units = m["units"].toObject();
        for (const sa::MetricInfo& info : sa::metricTable()) {
            const QString name = QString::fromUtf8(info.name.data(), qsizetype(info.name.size()));
            QCOMPARE(units[name].toString(),
                     QString::fromUtf8(info.unit.data(), qsizetype(info.unit.size())));
            QVERIFY2(m["joints"].toArray()[0].toObject().contains(name), qPrintable(name));
        }
        QCOMPARE(units["itae"].toString(), QString("rad·s²"));
    }

    void compareListsEveryControllerAndMatchesSingleRuns() {
        QTemporaryDir dir;
        const Result r = slidingarm(
            {"compare", ":paper-table1", "--duration", "0.2", "--out", dir.filePath("cmp")});
        QVERIFY2(r.code == 0, qPrintable(r.err + r.out));
        const QList<QByteArray> lines = readAll(dir.filePath("cmp/comparison.csv")).split('\n');
        const QByteArray md = readAll(dir.filePath("cmp/comparison.md"));
        QCOMPARE(lines.value(0),
                 QByteArray("controller,joint,status,rmsError,maxErrorAfter,"
                            "settlingTime,chattering,maxTorque,torqueEnergy,note,steadyRms,iae"));
        int row = 1;
        for (const sa::ControllerKind k : sa::allControllers()) {
            const QString name = QString::fromUtf8(sa::toString(k).data(), sa::toString(k).size());
            QVERIFY2(r.out.contains(name + ' '), qPrintable(name));
            QVERIFY2(md.contains(("| " + name + " | 1 |").toUtf8()), qPrintable(name));
            // Run in parallel, each result equals the same controller run alone.
            const QString single = dir.filePath(name);
            QCOMPARE(slidingarm({"run", ":paper-table1", "--duration", "0.2", "--controller", name,
                                 "--out", single})
                         .code,
                     0);
            const QJsonArray joints = readJson(single + "/metrics.json")["joints"].toArray();
            for (int j = 0; j < 2; ++j, ++row) {
                const QList<QByteArray> cells = lines.value(row).split(',');
                QCOMPARE(cells.value(0), name.toUtf8());
                QCOMPARE(cells.value(1).toInt(), j + 1);
                QCOMPARE(cells.value(2), QByteArray("finished"));
                const QJsonObject jm = joints[j].toObject();
                int c = 3;
                for (const char* key : {"rmsError", "maxErrorAfter", "settlingTime", "chattering",
                                        "maxTorque", "torqueEnergy"})
                    QCOMPARE(cells.value(c++).toDouble(), jm[key].toDouble());
            }
        }
        QCOMPARE(lines.size(), row + 1);  // a final newline, nothing more
        // --controllers picks a subset, in the given order.
        const Result two = slidingarm({"compare", ":paper-table1", "--duration", "0.05",
                                       "--controllers", "ctc,fsmc", "--out", dir.filePath("two")});
        QCOMPARE(two.code, 0);
        const QList<QByteArray> l2 = readAll(dir.filePath("two/comparison.csv")).split('\n');
        QCOMPARE(l2.size(), 6);
        QVERIFY(l2[1].startsWith("ctc,1,") && l2[3].startsWith("fsmc,1,"));
    }

    void sameScenarioSameBytes() {
        QTemporaryDir dir;
        for (const char* out : {"a", "b"})
            QCOMPARE(
                slidingarm({"run", ":paper-sine", "--duration", "1", "--out", dir.filePath(out)})
                    .code,
                0);
        const QByteArray a = readAll(dir.filePath("a/trajectory.csv"));
        QVERIFY(a.size() > 1000);
        QVERIFY(a == readAll(dir.filePath("b/trajectory.csv")));
        QVERIFY(readAll(dir.filePath("a/metrics.json")) == readAll(dir.filePath("b/metrics.json")));
    }

    void defaultOutputDirectory() {
        QTemporaryDir dir;
        QCOMPARE(slidingarm({"run", ":paper-square", "--duration", "0.01"}, dir.path()).code, 0);
        QVERIFY(QFile::exists(dir.filePath("slidingarm-out/paper-square/trajectory.csv")));
        QVERIFY(QFile::exists(dir.filePath("slidingarm-out/paper-square/metrics.json")));
    }

    void missingFiguresAreNullWithTheReason() {
        // 4 s with the settle window at 5 s: no late error exists.
        QTemporaryDir dir;
        const Result r = slidingarm({"run", ":paper-sine", "--duration", "4", "--out", dir.path()});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY2(r.out.contains("max|e| late: n/a, no sample at or after loop.settleWindow = 5 s"),
                 qPrintable(r.out));
        const QJsonObject j1 =
            readJson(dir.filePath("metrics.json"))["joints"].toArray()[0].toObject();
        QVERIFY(j1["maxErrorAfter"].isNull());
        QVERIFY(j1["maxErrorAfterNote"].toString().contains("the run ends at t = 4 s"));
        QVERIFY(j1["settlingTime"].isDouble());
        const Result c = slidingarm({"compare", ":paper-sine", "--controllers", "smc", "--duration",
                                     "4", "--out", dir.path()});
        QCOMPARE(c.code, 0);
        const QByteArray csv = readAll(dir.filePath("comparison.csv"));
        QVERIFY2(csv.contains("smc,1,finished,") && csv.contains(",,") &&
                     csv.contains("no sample at or after loop.settleWindow"),
                 csv.constData());
        QVERIFY(readAll(dir.filePath("comparison.md")).contains("| n/a |"));
    }

    // A duration that is not a whole number of control periods runs the nearest whole
    // number of steps, and the outputs say what ran, not what was asked.
    void durationRoundsToWholePeriodsAndSaysSo_data() {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QStringList>("extra");
        QTest::addColumn<int>("steps");
        QTest::addColumn<double>("time");
        QTest::addColumn<QString>("note");
        QTest::newRow("1.5 periods")
            << QByteArray("{}") << QStringList{"--duration", "0.0015"} << 2 << 0.002
            << "loop.duration = 0.0015 s at 1000 Hz is 1.5 control "
               "periods; ran the nearest whole number, 2 steps, to "
               "t = 0.002 s";
        QTest::newRow("fractional rate")
            << QByteArray(R"({"loop": {"rate": 1000.5, "duration": 1}})") << QStringList{} << 1001
            << 1001 / 1000.5 << "is 1000.5 control periods; ran the nearest whole";
        QTest::newRow("whole periods") << QByteArray(R"({"loop": {"rate": 333, "duration": 3}})")
                                       << QStringList{} << 999 << 3.0 << "";
    }
    void durationRoundsToWholePeriodsAndSaysSo() {
        QFETCH(QByteArray, json);
        QFETCH(QStringList, extra);
        QFETCH(int, steps);
        QFETCH(double, time);
        QFETCH(QString, note);
        QTemporaryDir dir;
        const QString file = writeScenario(dir, "s.json", json);
        const Result r = slidingarm(
            QStringList{"run", file, "--plant", "analytic", "--out", dir.path()} + extra);
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonObject m = readJson(dir.filePath("metrics.json"));
        QCOMPARE(m["steps"].toInt(), steps);
        QCOMPARE(m["totalSteps"].toInt(), steps);
        QVERIFY(std::abs(m["time"].toDouble() - time) < 1e-12);
        if (note.isEmpty()) {
            QVERIFY(!m.contains("durationNote"));
            QVERIFY(!r.out.contains("note:"));
        } else {
            QVERIFY2(m["durationNote"].toString().contains(note),
                     qPrintable(m["durationNote"].toString()));
            QVERIFY2(r.out.contains("  note: loop.duration = ") && r.out.contains(note),
                     qPrintable(r.out));
        }
        const QList<QByteArray> rows =
            readAll(dir.filePath("trajectory.csv")).trimmed().split('\n');
        QCOMPARE(rows.size(), steps + 1);  // the header, then one row per step from t = 0
    }

    void plotsAreDrawnOffscreen() {
        QTemporaryDir dir;
        const Result r = slidingarm({"run", ":paper-sine", "--duration", "0.2", "--out", dir.path(),
                                     "--plots", dir.filePath("plots")});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY(QFileInfo(dir.filePath("plots/positions.png")).size() > 0);
        QVERIFY(QFileInfo(dir.filePath("plots/positions.svg")).size() > 0);
    }

    void badInputExitsWith2_data() {
        QTest::addColumn<QByteArray>("json");  // empty: use `spec` as the scenario
        QTest::addColumn<QStringList>("extra");
        QTest::addColumn<QString>("named");
        const QStringList none;
        QTest::newRow("malformed") << QByteArray("{\"arm\": ") << none << "not valid JSON";
        QTest::newRow("out of range") << QByteArray(R"({"nftsmc": {"beta": 2.3}})") << none
                                      << "nftsmc.beta = 2.3: must lie in (1, 2)";
        QTest::newRow("unknown field")
            << QByteArray(R"({"arm": {"mass": 1}})") << none << "arm.mass: unknown field";
        QTest::newRow("wrong type") << QByteArray(R"({"loop": {"rate": "fast"}})") << none
                                    << "loop.rate = \"fast\": must be a number";
        QTest::newRow("negative duration")
            << QByteArray("{}") << QStringList{"--duration", "-1"} << "loop.duration = -1";
        QTest::newRow("duration not a number")
            << QByteArray("{}") << QStringList{"--duration", "abc"} << "--duration";
        QTest::newRow("unknown controller")
            << QByteArray("{}") << QStringList{"--controller", "pid"}
            << "--controller = pid: must be one of nftsmc-t2, nftsmc, fsmc, tsmc, ntsmc, smc, ctc, "
               "sta";
        QTest::newRow("unknown plant")
            << QByteArray("{}") << QStringList{"--plant", "ode"} << "--plant = ode: must be";
        QTest::newRow("plant with a space") << QByteArray("{}") << QStringList{"--plant", " bullet"}
                                            << "--plant = \" bullet\": must";
        QTest::newRow("option twice")
            << QByteArray("{}") << QStringList{"--duration", "0.5", "--duration", "0.7"}
            << "--duration = 0.7: given more than once";
        QTest::newRow("out twice") << QByteArray("{}") << QStringList{"--out", "elsewhere"}
                                   << "--out = elsewhere: given more than once";
        QTest::newRow("empty option value") << QByteArray("{}") << QStringList{"--plant", ""}
                                            << "--plant = \"\": must not be empty";
        QTest::newRow("unknown option")
            << QByteArray("{}") << QStringList{"--frobnicate"} << "frobnicate";
    }
    void badInputExitsWith2() {
        QFETCH(QByteArray, json);
        QFETCH(QStringList, extra);
        QFETCH(QString, named);
        QTemporaryDir dir;
        const QString file = writeScenario(dir, "bad.json", json);
        const Result r = slidingarm(QStringList{"run", file, "--out", dir.path()} + extra);
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains(named), qPrintable(r.err));
        if (extra.isEmpty()) QVERIFY2(r.err.contains(file + ": "), qPrintable(r.err));
        QVERIFY(!QFile::exists(dir.filePath("trajectory.csv")));
        QCOMPARE(r.err.count('\n'), 1);  // one line
    }
    void otherBadInput() {
        QCOMPARE(slidingarm({"run"}).code, 2);
        QCOMPARE(slidingarm({"run", "/nonexistent.json"}).code, 2);
        const Result p = slidingarm({"run", ":nope"});
        QCOMPARE(p.code, 2);
        QVERIFY2(p.err.contains(":paper-table1"), qPrintable(p.err));
        const Result c = slidingarm({"compare", ":paper-sine", "--controllers", "fsmc,pid"});
        QCOMPARE(c.code, 2);
        QVERIFY2(c.err.contains("unknown controller pid; one of nftsmc-t2, nftsmc"),
                 qPrintable(c.err));
        // Empty arguments: one line, exit 2, no Qt warning before it.
        for (const QStringList& args :
             {QStringList{"run", ""}, QStringList{"compare", ""}, QStringList{"run", " "},
              QStringList{"run", ":paper-sine", "--out", ""}}) {
            const Result e = slidingarm(args);
            QCOMPARE(e.code, 2);
            QCOMPARE(e.err.count('\n'), 1);
            QVERIFY2(e.err.startsWith("slidingarm: "), qPrintable(e.err));
        }
    }

    void nonUtf8NamesAreRefusedNotRewritten() {
        // Qt reads argv as UTF-8 and turns a stray byte into U+FFFD: "r\xfe" and "r\xff"
        // would both name "r\uFFFD", and an existing "bad\xff.json" none. The shell passes
        // the bytes as they are (QProcess can only pass valid text).
        QTemporaryDir dir;
        const QByteArray root = QFile::encodeName(dir.path());
        {
            QFile f(QFile::decodeName(root + "/good.json"));
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("{}");
        }
        QVERIFY(::rename(root + "/good.json", root + "/bad\xff.json") == 0);
        const auto viaShell = [&](const QString& script) {
            QProcess p;
            p.setWorkingDirectory(dir.path());
            p.start("sh", {"-c", script, SLIDINGARM_EXE});
            p.waitForFinished(60'000);
            return Result{p.exitCode(), QString::fromUtf8(p.readAllStandardOutput()),
                          QString::fromUtf8(p.readAllStandardError())};
        };
        const Result file =
            viaShell(R"sh(exec "$0" run "$(printf 'bad\377.json')" --duration 0.01)sh");
        QCOMPARE(file.code, 2);
        QVERIFY2(file.err.contains(R"(argument 2 = "bad\xff.json": is not UTF-8)"),
                 qPrintable(file.err));
        QCOMPARE(file.err.count('\n'), 1);
        for (const char* out : {R"(r\376)", R"(r\377)"}) {
            const Result r = viaShell(
                QString(R"sh(exec "$0" run :paper-sine --duration 0.01 --out "$(printf '%1')")sh")
                    .arg(out));
            QCOMPARE(r.code, 2);
            QVERIFY2(r.err.contains("is not UTF-8"), qPrintable(r.err));
        }
        const Result gui = viaShell(R"sh(exec "$0" gui --screenshot "$(printf 'x\377.png')")sh");
        QCOMPARE(gui.code, 2);
        QVERIFY2(gui.err.contains("is not UTF-8"), qPrintable(gui.err));
        // Nothing was written under any name: the folder holds the scenario alone (read
        // with POSIX calls: Qt cannot name such a file either).
        QStringList names;
        if (DIR* d = ::opendir(root.constData())) {
            while (const dirent* e = ::readdir(d))
                if (std::strcmp(e->d_name, ".") != 0 && std::strcmp(e->d_name, "..") != 0)
                    names << QString::fromLatin1(e->d_name);
            ::closedir(d);
        }
        QCOMPARE(names, QStringList{QString::fromLatin1("bad\xff.json")});
        QCOMPARE(::unlink(root + "/bad\xff.json"), 0);
    }
    void presetNamesInMessagesAreQuoted() {
        const Result r = slidingarm({"run", ":paper\nsine"});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.startsWith(R"(slidingarm: ":paper\nsine": no such preset)"),
                 qPrintable(r.err));
        QCOMPARE(r.err.count('\n'), 1);
    }
    void aLawOffTheNftsmcSurfaceHasNoFiniteTimeBound() {
        // Eqs. (21)-(23) bound the nftsmc surface's reaching time; ctc does not use it.
        QTemporaryDir dir;
        const Result ctc = slidingarm({"run", ":paper-sine", "--controller", "ctc", "--duration",
                                       "0.05", "--out", dir.filePath("ctc")});
        QCOMPARE(ctc.code, 0);
        QVERIFY2(ctc.out.contains("none for ctc, which does not use the nftsmc surface"),
                 qPrintable(ctc.out));
        QVERIFY2(!ctc.out.contains("bound of the nftsmc surface, joint"), qPrintable(ctc.out));
        const QJsonObject b =
            readJson(dir.filePath("ctc/metrics.json"))["finiteTimeBound"].toObject();
        const QJsonObject j1 = b["joints"].toArray()[0].toObject();
        QCOMPARE(j1["finite"].toBool(), false);
        QVERIFY(j1["tc"].isNull());
        QVERIFY2(j1["note"].toString().contains("ctc does not use the nftsmc surface"),
                 qPrintable(j1["note"].toString()));
        const Result nftsmc = slidingarm({"run", ":paper-sine", "--controller", "nftsmc",
                                          "--duration", "0.05", "--out", dir.filePath("n")});
        QCOMPARE(nftsmc.code, 0);
        QVERIFY2(nftsmc.out.contains("finite-time bound of the nftsmc surface, joint 1"),
                 qPrintable(nftsmc.out));
    }

    void divergenceExitsWith3AndKeepsTheRecord() {
        // Computed torque with stiff gains sampled at 5 Hz: the discrete loop is unstable
        // and the state grows past loop.divergeLimit.
        QTemporaryDir dir;
        const QString file =
            writeScenario(dir, "diverge.json",
                          R"({"controller": {"kind": "ctc"}, "ctc": {"kp": 400, "kd": 40},
                "loop": {"rate": 5, "duration": 60, "divergeLimit": 100}})");
        const Result r = slidingarm({"run", file, "--out", dir.path()});
        QCOMPARE(r.code, 3);
        QVERIFY2(r.err.contains("diverged at t = ") && r.err.contains("q = ("), qPrintable(r.err));
        const QJsonObject m = readJson(dir.filePath("metrics.json"));
        QCOMPARE(m["status"].toString(), QString("diverged"));
        const qint64 steps = m["steps"].toInteger();
        QVERIFY(steps >= 1 && steps < m["totalSteps"].toInteger());
        QCOMPARE(qint64(readCsv(dir.filePath("trajectory.csv")).rows.size()), steps);
        // A diverged run neither settled nor has a late error: null, with the reason.
        const QJsonObject j1 = m["joints"].toArray()[0].toObject();
        QVERIFY(j1["maxErrorAfter"].isNull() && j1["settlingTime"].isNull());
        QVERIFY(j1["settlingTimeNote"].toString().startsWith("the run diverged at t = "));
        // compare reports the same and still writes its table.
        const Result c = slidingarm({"compare", file, "--controllers", "ctc", "--out", dir.path()});
        QCOMPARE(c.code, 3);
        QVERIFY(readAll(dir.filePath("comparison.csv")).contains("ctc,1,diverged"));
        // ... and says so on stderr: one line naming the controller, the time and the state.
        QCOMPARE(c.err.count('\n'), 1);
        QVERIFY2(c.err.contains(file + ": ctc diverged at t = ") && c.err.contains("q = ("),
                 qPrintable(c.err));
    }
};

QTEST_GUILESS_MAIN(TestCli)
#include "test_cli.moc"
