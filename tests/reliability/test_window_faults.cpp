// The window's faults: a diverging run pauses with a message and what was
// recorded stays exportable; a refused scenario file shows the same one-line
// message as the command line and leaves the settings as they were.
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QLabel>
#include <QProcess>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>

#include "ControlPanel.h"
#include "Export.h"
#include "MainWindow.h"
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
};

QTEST_MAIN(TestWindowFaults)
#include "test_window_faults.moc"
