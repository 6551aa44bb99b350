// The window's faults: a diverging run pauses with a message and what was
// recorded stays exportable; a refused scenario file shows the same one-line
// message as the command line and leaves the settings as they were.
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QProcess>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>

#include "OutOfRange.h"
#include "WindowTest.h"
#include "export/RunCsv.h"
#include "io/ExportRecord.h"
#include "io/ScenarioIo.h"
#include "settings/ControlPanel.h"
#include "sim/Simulation.h"
#include "window/MainWindow.h"

using namespace sa;

namespace {

// Computed torque with stiff gains sampled at 5 Hz: the discrete loop is
// unstable and the state grows past loop.divergeLimit (as in tests/app/test_cli).
Scenario diverging() {
    Scenario s;
    s.plant.kind = PlantKind::Analytic;
    s.control.controller.kind = ControllerKind::Ctc;
    s.control.ctc.kp = 400.0;
    s.control.ctc.kd = 40.0;
    s.loop.rate = 5.0;
    s.loop.duration = 60.0;
    s.loop.divergeLimit = 100.0;
    return s;
}

QLabel* alert(const ui::MainWindow& w) {
    for (QLabel* l : w.statusBar()->findChildren<QLabel*>())
        if (l->text().startsWith("Diverged")) return l;
    return nullptr;
}

// The built program's window, offscreen, with its own settings folder; a run that
// outlasts timeoutMs is killed and fails (code -1), so a hang cannot hang the suite.
struct Gui {
    int code = -1;
    QString err, out;
};
Gui runGui(const QStringList& args, const QString& configHome, int timeoutMs = 60'000) {
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("QT_QPA_PLATFORM", "offscreen");
    // The settings folder doubles as the runtime folder (QTemporaryDir makes it 0700).
    env.insert("XDG_CONFIG_HOME", configHome);
    env.insert("XDG_RUNTIME_DIR", configHome);
    p.setProcessEnvironment(env);
    p.start(QStringLiteral(SLIDINGARM_EXE), QStringList{"gui"} + args);
    if (!p.waitForFinished(timeoutMs)) {
        p.kill();
        p.waitForFinished();
        return {-1, "timed out", {}};
    }
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1,
            QString::fromUtf8(p.readAllStandardError()),
            QString::fromUtf8(p.readAllStandardOutput())};
}

void writeFile(const QString& path, const QByteArray& bytes) {
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(bytes);
}

QStringList entries(const QString& dir) {
    return QDir(dir).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot, QDir::Name);
}

QByteArray readAll(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

}  // namespace

class TestWindowFaults : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { test::useTestPaths(); }
    void init() { QTest::failOnWarning(QRegularExpression(".*")); }

    void divergencePausesWithAMessageAndKeepsTheRun() {
        // The oracle: the same scenario stepped by the core alone.
        Simulation alone(diverging(), 0);
        while (!alone.finished() && alone.status() != RunStatus::Diverged) alone.step();
        QCOMPARE(alone.status(), RunStatus::Diverged);

        ui::MainWindow w(false);
        w.useScenario(diverging());
        w.setSpeed(ui::SimulationWorker::kAsFastAsPossible);
        w.setRunning(true);
        QTRY_VERIFY(alert(w) && alert(w)->isVisibleTo(&w));
        QTRY_VERIFY(!w.worker().running());
        const QString text = alert(w)->text();
        QVERIFY2(text.contains(QString::fromStdString(alone.divergenceMessage())),
                 qPrintable(text));
        // Every step up to the divergence reached the window, and no step after it.
        QTRY_COMPARE(qint64(w.history().samples().size()), qint64(alone.stepCount()));
        w.setRunning(true);  // a diverged run does not go on
        QTest::qWait(100);
        QCOMPARE(qint64(w.history().samples().size()), qint64(alone.stepCount()));

        QTemporaryDir dir;
        QString error;
        QVERIFY2(ui::writeRunCsv(w.history().samples(), dir.filePath("run.csv"), &error),
                 qPrintable(error));
        QFile f(dir.filePath("run.csv"));
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(qint64(f.readAll().count('\n')), qint64(alone.stepCount()) + 1);  // + header

        w.reset();  // Reset starts again and hides the message
        QTRY_VERIFY(!alert(w)->isVisibleTo(&w));
    }

    void refusedScenarioKeepsTheSettings() {
        QTemporaryDir dir;
        const QString path = dir.filePath("bad.json");
        {
            QFile f(path);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(R"({"nftsmc": {"k1": 3, "beta": 2.3}})");
        }
        ui::MainWindow w(false);
        Scenario s;
        s.plant.kind = PlantKind::Analytic;
        s.control.nftsmc.k1 = 1.25;
        w.useScenario(s);
        QTRY_COMPARE(w.appliedGeneration(), w.lastPosted());
        const QByteArray before = io::scenarioToJson(w.controls().scenario());
        const quint64 posted = w.lastPosted();

        QString error;
        QVERIFY(!w.loadScenario(path, &error));
        QCOMPARE(error, path + ": nftsmc.beta = 2.3: must lie in (1, 2)");
        QCOMPARE(io::scenarioToJson(w.controls().scenario()), before);  // k1 not taken either
        QCOMPARE(w.lastPosted(), posted);                               // nothing sent to the loop
        QCOMPARE(w.applied().control.nftsmc.k1, 1.25);

        // The same words as `slidingarm run`, which exits with 2.
        QProcess p;
        p.start(QStringLiteral(SLIDINGARM_EXE), {"run", path, "--out", dir.filePath("out")});
        QVERIFY(p.waitForFinished(60'000));
        QCOMPARE(p.exitCode(), 2);
        QCOMPARE(QString::fromUtf8(p.readAllStandardError()), "slidingarm: " + error + "\n");
    }

    // A scripted window run that diverges ends (it used to wait forever), writes the
    // screenshot asked for, prints the divergence on stderr and exits 3, as `run` does.
    void scriptedDivergenceExitsWith3() {
        QTemporaryDir dir;
        const QString path = dir.filePath("div.json");
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(R"({"ctc": {"kp": 10000, "kd": 1000}, "controller": {"kind": "ctc"},
                    "loop": {"rate": 10, "duration": 20}})");
        f.close();
        QProcess p;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("QT_QPA_PLATFORM", "offscreen");
        p.setProcessEnvironment(env);
        const QString shot = dir.filePath("div.png");
        p.start(QStringLiteral(SLIDINGARM_EXE),
                {"gui", "--scenario", path, "--run-for", "1", "--screenshot", shot, "--quit"});
        QVERIFY(p.waitForFinished(60'000));
        const QString err = QString::fromUtf8(p.readAllStandardError());
        QCOMPARE(p.exitCode(), 3);
        QVERIFY2(err.contains("slidingarm gui: diverged at t = "), qPrintable(err));
        QVERIFY(QFileInfo(shot).size() > 0);
    }

    // Window options that are not numbers in their range, unknown or repeated: exit 2
    // with one line naming the option (they used to hang, exit 1 or pass unseen).
    void badWindowOptionsExitWith2_data() {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("message");
        QTest::newRow("run-for inf") << QStringList{"--run-for", "inf", "--quit"}
                                     << "--run-for = inf: must be a number in (0, 86400]";
        QTest::newRow("run-for 1e308") << QStringList{"--run-for", "1e308", "--quit"}
                                       << "--run-for = 1e308: must be a number in (0, 86400]";
        QTest::newRow("speed nan") << QStringList{"--speed", "nan", "--quit"}
                                   << "--speed = nan: must be 0 or lie in [0.1, 10]";
        QTest::newRow("bogus") << QStringList{"--bogus"} << "Unknown option 'bogus'.";
        QTest::newRow("latency abc") << QStringList{"--profile-latency", "abc"}
                                     << "--profile-latency = abc: must be a number in [1, 100000]";
        QTest::newRow("latency -5") << QStringList{"--profile-latency", "-5"}
                                    << "--profile-latency = -5: must be a number in [1, 100000]";
    }
    void badWindowOptionsExitWith2() {
        QFETCH(QStringList, args);
        QFETCH(QString, message);
        QTemporaryDir config;
        const Gui g = runGui(args, config.path());
        QCOMPARE(g.code, 2);
        QVERIFY2(g.err.startsWith("slidingarm gui: " + message), qPrintable(g.err));
        QCOMPARE(g.err.count('\n'), 1);
    }

    // Every generated out-of-range scenario (each numeric field at and past its range
    // ends, tests/support/OutOfRange.h) is refused by the window as by `run`: exit 2,
    // and the same message after the program's prefix.
    void generatedBadScenariosAreRefusedAsByRun() {
        QTemporaryDir dir, config;
        const std::vector<OutOfRangeCase> cases = outOfRangeCases();
        QVERIFY(cases.size() > 60);
        int i = 0;
        for (const OutOfRangeCase& c : cases) {
            const QString path = dir.filePath(QString("bad%1.json").arg(i++));
            QFile f(path);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(c.json);
            f.close();
            QProcess cli;
            cli.start(QStringLiteral(SLIDINGARM_EXE), {"run", path, "--out", dir.filePath("out")});
            QVERIFY(cli.waitForFinished(60'000));
            QCOMPARE(cli.exitCode(), 2);
            const QString said = QString::fromUtf8(cli.readAllStandardError());
            QVERIFY2(said.startsWith("slidingarm: " + path + ": " + c.field + " = "),
                     qPrintable(said));
            const Gui g = runGui({"--scenario", path, "--quit"}, config.path());
            QCOMPARE(g.code, 2);
            QCOMPARE(g.err.mid(QString("slidingarm gui: ").size()),
                     said.mid(QString("slidingarm: ").size()));
        }
        QVERIFY(!QFile::exists(config.filePath("slidingarm/slidingarm.conf")));
    }

    // Scripted and --fresh runs neither read nor write the user's saved settings.
    void scriptedRunsLeaveTheSavedSettingsAlone() {
        QTemporaryDir config;
        QVERIFY(QDir(config.path()).mkpath("slidingarm"));
        const QString conf = config.filePath("slidingarm/slidingarm.conf");
        const QByteArray saved = "[view]\nspeed=2\nwindowSeconds=5\n";
        {
            QFile f(conf);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(saved);
        }
        for (const QStringList& args :
             {QStringList{"--scenario", ":paper-square", "--run-for", "0.05", "--quit"},
              QStringList{"--fresh", "--quit"},
              QStringList{"--screenshot", config.filePath("a.png"), "--quit"}}) {
            const Gui g = runGui(args, config.path());
            QVERIFY2(g.code == 0, qPrintable(g.err));
            QCOMPARE(readAll(conf), saved);
        }
    }

    // A branch time off the control grid (1 ms here) branches at the nearest step and
    // says so; the window used to wait there forever, idle. On the grid, no note. The
    // figures' record shows the branch, from that step on.
    void offGridBranchTimesBranchAtTheNearestStep_data() {
        QTest::addColumn<QString>("at");
        QTest::addColumn<double>("step");  // the nearest step's time
        QTest::addColumn<bool>("onGrid");
        QTest::newRow("0.2004") << "0.2004" << 0.2 << false;
        QTest::newRow("0.2005") << "0.2005" << 0.201 << false;  // half-way: the later step
        QTest::newRow("0.2006") << "0.2006" << 0.201 << false;
        QTest::newRow("0.3333") << "0.3333" << 0.333 << false;
        QTest::newRow("0.1234") << "0.1234" << 0.123 << false;
        QTest::newRow("0.0015") << "0.0015" << 0.002 << false;
        QTest::newRow("0.4995") << "0.4995" << 0.5 << false;  // --run-for's step: refused
        QTest::newRow("0.25 on the grid") << "0.25" << 0.25 << true;
    }
    void offGridBranchTimesBranchAtTheNearestStep() {
        QFETCH(QString, at);
        QFETCH(double, step);
        QFETCH(bool, onGrid);
        QTemporaryDir config;
        const QString figs = config.filePath("figs");
        const Gui g = runGui({"--fresh", "--scenario", ":paper-sine", "--speed", "0", "--run-for",
                              "0.5", "--branch-at", at, "--set", "reaching.k01=10",
                              "--export-charts", figs, "--export-range", "run", "--quit"},
                             config.path(), 30'000);
        if (step == 0.5) {
            QCOMPARE(g.code, 2);
            QCOMPARE(g.err, "slidingarm gui: --branch-at = " + at +
                                ": must come before --run-for, which ends at t = 0.5 s; at "
                                "1000 Hz the nearest step to it is t = 0.5 s\n");
            return;
        }
        QVERIFY2(g.code == 0, qPrintable(g.err));
        QVERIFY2(!g.err.contains("slidingarm gui:"), qPrintable(g.err));
        const QString note = "note: --branch-at = " + at +
                             " s is not on the control grid (1000 Hz); branches at the nearest "
                             "step, t = " +
                             QString::number(step) + " s\n";
        QVERIFY2(onGrid ? !g.out.contains("note:") : g.out.contains(note), qPrintable(g.out));
        const QJsonArray runs =
            QJsonDocument::fromJson(readAll(figs + "/charts.json")).object()["runs"].toArray();
        QCOMPARE(runs.size(), 2);
        QCOMPARE(runs[1]["timeRange"].toArray()[0].toDouble(), step);
        QCOMPARE(runs[1]["scenario"]["reaching"]["k01"].toDouble(), 10.0);
        QCOMPARE(runs[0]["timeRange"].toArray()[1].toDouble(), 0.499);  // both ran to the end
        QCOMPARE(runs[1]["timeRange"].toArray()[1].toDouble(), 0.499);
    }

    // --run-for off the grid ends at the nearest step, with or without a branch.
    void offGridRunForEndsAtTheNearestStep() {
        QTemporaryDir config;
        const QString shot = config.filePath("end.png");
        const Gui g = runGui({"--fresh", "--scenario", ":paper-sine", "--speed", "0", "--run-for",
                              "0.2004", "--screenshot", shot, "--quit"},
                             config.path(), 30'000);
        QVERIFY2(g.code == 0, qPrintable(g.err));
        QVERIFY2(g.out.contains("note: --run-for = 0.2004 s is not on the control grid "
                                "(1000 Hz); runs to the nearest step, t = 0.2 s\n"),
                 qPrintable(g.out));
        QVERIFY2(g.out.contains("at t = 0.200 s"), qPrintable(g.out));
    }

    // A branch that cannot be made is refused before the window opens (exit 2, one
    // line); the window used to run and exit 0, without the branch, saying nothing.
    void branchesThatCannotBeMadeAreRefused_data() {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("message");
        QTest::newRow("after the run's end")
            << QStringList{"--duration", "1", "--run-for", "3", "--branch-at", "2"}
            << "--branch-at = 2: must lie inside the run, which ends at t = 1 s (loop.duration)";
        QTest::newRow("at the run's end")
            << QStringList{"--duration", "1", "--run-for", "3", "--branch-at", "1"}
            << "--branch-at = 1: must lie inside the run, which ends at t = 1 s (loop.duration)";
        QTest::newRow("eight runs")
            << QStringList{"--compare",   "nftsmc-t2,nftsmc,fsmc,tsmc,ntsmc,smc,ctc,sta",
                           "--run-for",   "0.3",
                           "--branch-at", "0.1"}
            << "--branch-at = 0.1: --compare gives 8 runs, the most the window holds side by "
               "side; a branch needs room for one more";
        QTest::newRow("before the first step")
            << QStringList{"--run-for", "0.3", "--branch-at", "0.0004"}
            << "--branch-at = 0.0004: must come at least one control step (0.001 s at 1000 "
               "Hz) into the run";
        QTest::newRow("initial state")
            << QStringList{"--run-for", "0.3", "--branch-at", "0.2", "--set", "initial.q1=1"}
            << "--set = initial.q1=1: initial.q1 acts only from a run's start (at a reset); the "
               "branch goes on from the run's state at --branch-at";
        QTest::newRow("control rate")
            << QStringList{"--run-for", "0.3", "--branch-at", "0.2", "--set", "loop.rate=500"}
            << "--set = loop.rate=500: loop.rate acts only from a run's start (at a reset); the "
               "branch goes on from the run's state at --branch-at";
        QTest::newRow("duration before the branch")
            << QStringList{"--run-for", "0.3", "--branch-at", "0.2", "--set", "loop.duration=0.1"}
            << "--set = loop.duration=0.1: loop.duration must exceed --branch-at = 0.2 s, where "
               "the branch starts";
        QTest::newRow("duration at the branch")
            << QStringList{"--run-for", "0.3", "--branch-at", "0.2", "--set", "loop.duration=0.2"}
            << "--set = loop.duration=0.2: loop.duration must exceed --branch-at = 0.2 s, where "
               "the branch starts";
    }
    void branchesThatCannotBeMadeAreRefused() {
        QFETCH(QStringList, args);
        QFETCH(QString, message);
        QTemporaryDir config;
        const Gui g = runGui(QStringList{"--fresh", "--scenario", ":paper-sine", "--speed", "0"} +
                                 args + QStringList{"--quit"},
                             config.path(), 30'000);
        QCOMPARE(g.err, "slidingarm gui: " + message + "\n");
        QCOMPARE(g.code, 2);
    }

    // A branch's settings that act mid-run are taken: the branch runs to --run-for.
    void aLongerBranchDurationIsTaken() {
        QTemporaryDir config;
        const Gui g = runGui(
            {"--fresh", "--scenario", ":paper-sine", "--speed", "0", "--duration", "0.3",
             "--run-for", "0.5", "--branch-at", "0.2", "--set", "loop.duration=0.5", "--quit"},
            config.path(), 30'000);
        QVERIFY2(g.code == 0, qPrintable(g.err));
        QVERIFY2(!g.err.contains("slidingarm gui:"), qPrintable(g.err));
    }

    // A clip's record is named after the whole clip's name, CLIP.gif.json: it used to be
    // CLIP.json, the user's scenario of that name (overwritten), and one record for the
    // clips a.gif, a.webm and a.mp4 of one folder (the last one's).
    void aClipsRecordTakesNoOtherFilesName() {
        QTemporaryDir dir, config;
        const QByteArray scenario = R"({"loop": {"duration": 5}, "plant": {"kind": "analytic"}})";
        writeFile(dir.filePath("short.json"), scenario);
        for (const char* clip : {"short.gif", "short.webm"}) {
            const Gui g =
                runGui({"--fresh", "--scenario", dir.filePath("short.json"), "--speed", "0",
                        "--run-for", "0.3", "--record", dir.filePath(clip), "--quit"},
                       config.path());
            QVERIFY2(g.code == 0, qPrintable(g.err));
            QCOMPARE(readAll(dir.filePath("short.json")), scenario);
            const QJsonObject record =
                QJsonDocument::fromJson(readAll(dir.filePath(clip + QString(".json")))).object();
            QCOMPARE(record["what"].toString(), "clip");
            QCOMPARE(record["files"].toArray(), QJsonArray{clip});
        }
        QCOMPARE(entries(dir.path()), (QStringList{"short.gif", "short.gif.json", "short.json",
                                                   "short.webm", "short.webm.json"}));
    }

    // The window's Export run and Export all runs: the record is CSV.csv.json, and a
    // file named CSV.json (a scenario) stays as it was.
    void aCsvsRecordTakesNoOtherFilesName() {
        QTemporaryDir dir;
        writeFile(dir.filePath("trajectory.json"), "mine");
        std::vector<Sample> samples(3);
        QString error;
        QVERIFY2(ui::writeRunCsv(samples, dir.filePath("trajectory.csv"), &error, "{}\n"),
                 qPrintable(error));
        QCOMPARE(readAll(dir.filePath("trajectory.json")), QByteArray("mine"));
        QCOMPARE(readAll(dir.filePath("trajectory.csv.json")), QByteArray("{}\n"));
        QCOMPARE(io::recordPathFor(dir.filePath("clip.mp4")), dir.filePath("clip.mp4.json"));
    }

    // Names of 254 bytes, as long as a folder takes but one: the screenshot and the clip
    // (whose record needs 5 bytes more: a clip of 250 bytes) are written; they used to
    // be refused, "File name too long", for the temporary name's 8 bytes more.
    void theLongestNamesAreWritten() {
        QTemporaryDir dir, config;
        const QString shot = dir.filePath(QString(250, 's') + ".png");
        const QString clip = dir.filePath(QString(246, 'c') + ".gif");
        QCOMPARE(QFileInfo(shot).fileName().size(), 254);
        writeFile(shot, "earlier");  // replaced: its backup name is longer still
        const Gui g = runGui({"--fresh", "--scenario", ":paper-sine", "--speed", "0", "--run-for",
                              "0.2", "--screenshot", shot, "--record", clip, "--quit"},
                             config.path());
        QVERIFY2(g.code == 0, qPrintable(g.err));
        QVERIFY(readAll(shot).startsWith("\x89PNG"));
        QVERIFY(QFileInfo(clip).size() > 0);
        QCOMPARE(QFileInfo(clip + ".json").fileName().size(), 255);
        QCOMPARE(entries(dir.path()),
                 (QStringList{QFileInfo(clip).fileName(), QFileInfo(clip).fileName() + ".json",
                              QFileInfo(shot).fileName()}));
    }

    // Every scripted output is checked before the window opens: exit 2, one line, and
    // nothing written (--screenshot out.jpg used to run the whole window, then exit 1).
    void badOutputsAreRefusedUpFront_data() {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("message");  // %1: the folder
        QTest::newRow("screenshot jpg")
            << QStringList{"--run-for", "0.2", "--screenshot", "%1/out.jpg"}
            << "--screenshot = %1/out.jpg: must end in .png, .svg or .pdf";
        QTest::newRow("screenshot a folder") << QStringList{"--screenshot", "%1/taken.png"}
                                             << "--screenshot = %1/taken.png: is a folder";
        QTest::newRow("screenshot under a file")
            << QStringList{"--screenshot", "%1/file/out.png"}
            << "--screenshot = %1/file/out.png: %1/file is a file, not a folder";
        QTest::newRow("screenshot name too long")
            << QStringList{"--screenshot", "%1/" + QString(252, 'n') + ".png"}
            << "--screenshot = %1/" + QString(252, 'n') +
                   ".png: its name is 256 bytes, more than the 255 a file name can have here";
        QTest::newRow("record name too long for its record")
            << QStringList{"--run-for", "0.2", "--record", "%1/" + QString(247, 'n') + ".gif"}
            << "--record = %1/" + QString(247, 'n') +
                   ".gif: its record's name would be 256 bytes, more than the 255 a file name "
                   "can have here";
        QTest::newRow("record under a file")
            << QStringList{"--run-for", "0.2", "--record", "%1/file/clip.gif"}
            << "--record = %1/file/clip.gif: %1/file is a file, not a folder";
        QTest::newRow("export charts into a file")
            << QStringList{"--run-for", "0.2", "--export-charts", "%1/file"}
            << "--export-charts = %1/file: is a file, not a folder";
        QTest::newRow("export charts under a file")
            << QStringList{"--run-for", "0.2", "--export-charts", "%1/file/figs"}
            << "--export-charts = %1/file/figs: %1/file is a file, not a folder";
    }
    void badOutputsAreRefusedUpFront() {
        QFETCH(QStringList, args);
        QFETCH(QString, message);
        QTemporaryDir dir, config;
        QVERIFY(QDir(dir.path()).mkdir("taken.png"));
        writeFile(dir.filePath("file"), "mine");
        for (QString& a : args) a.replace("%1", dir.path());
        const Gui g = runGui(QStringList{"--fresh", "--speed", "0"} + args + QStringList{"--quit"},
                             config.path(), 30'000);
        QCOMPARE(g.err, "slidingarm gui: " + message.arg(dir.path()) + "\n");
        QCOMPARE(g.code, 2);
        QCOMPARE(entries(dir.path()), (QStringList{"file", "taken.png"}));
    }

    // A settings file that cannot be read: the window starts from the defaults, says
    // so in one line (status bar and stderr) and keeps the old file beside the new.
    void unreadableSettingsGiveDefaultsAndANotice() {
        const QString conf = QSettings().fileName();
        QVERIFY(QDir().mkpath(QFileInfo(conf).path()));
        QFile::remove(conf);
        {
            QSettings s;
            s.setValue("scenario/last", QByteArray(R"({"loop": {"rate": -5}})"));
        }
        ui::MainWindow w(true);
        QVERIFY2(w.statusBar()->currentMessage().startsWith("The saved settings " + conf +
                                                            " could not be read ("),
                 qPrintable(w.statusBar()->currentMessage()));
        QVERIFY2(w.statusBar()->currentMessage().contains("loop.rate = -5: must lie in"),
                 qPrintable(w.statusBar()->currentMessage()));
        QVERIFY(!w.statusBar()->currentMessage().contains('\n'));
        QCOMPARE(io::scenarioToJson(w.controls().scenario()), io::scenarioToJson(Scenario{}));
        QVERIFY(readAll(conf + ".corrupt").contains("rate"));
        w.close();  // saves the defaults over the unreadable file
        QVERIFY(QSettings().value("scenario/last").toByteArray().contains("\"rate\""));
        QFile::remove(conf + ".corrupt");

        // Not an INI file at all.
        {
            QFile f(conf);
            QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
            f.write("[scenario\n\x01\xff\xfe garbage = = [[\n");
        }
        ui::MainWindow w2(true);
        QVERIFY2(w2.statusBar()->currentMessage().contains("could not be read"),
                 qPrintable(w2.statusBar()->currentMessage()));
        QVERIFY(QFile::exists(conf + ".corrupt"));
        w2.close();
        QFile::remove(conf + ".corrupt");
        QFile::remove(conf);
    }
};

QTEST_MAIN(TestWindowFaults)
#include "test_window_faults.moc"
