// The window's faults: a diverging run pauses with a message and what was
// recorded stays exportable; a refused scenario file shows the same one-line
// message as the command line and leaves the settings as they were.
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QLabel>
#include <QProcess>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>

#include "ControlPanel.h"
#include "Export.h"
#include "MainWindow.h"
#include "OutOfRange.h"
#include "io/ScenarioIo.h"
#include "sim/Simulation.h"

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

// The built program's window, offscreen, with its own settings folder.
struct Gui {
    int code = -1;
    QString err;
};
Gui runGui(const QStringList& args, const QString& configHome) {
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("QT_QPA_PLATFORM", "offscreen");
    // The settings folder doubles as the runtime folder (QTemporaryDir makes it 0700).
    env.insert("XDG_CONFIG_HOME", configHome);
    env.insert("XDG_RUNTIME_DIR", configHome);
    p.setProcessEnvironment(env);
    p.start(QStringLiteral(SLIDINGARM_EXE), QStringList{"gui"} + args);
    if (!p.waitForFinished(60'000)) {
        p.kill();
        p.waitForFinished();
        return {-1, "timed out"};
    }
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1,
            QString::fromUtf8(p.readAllStandardError())};
}

QByteArray readAll(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

}  // namespace

class TestWindowFaults : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        qputenv("XDG_RUNTIME_DIR", QDir::tempPath().toUtf8());
    }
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
