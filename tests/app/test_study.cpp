// `slidingarm study` as a user runs it: a validation row is what `run` gives for the same
// scenario with the tuned file's gains, the output does not depend on --jobs, bad input
// exits 2 naming the option, an interruption writes nothing.
#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QTest>

#include <signal.h>

#include "CsvTable.h"
#include "RunProgram.h"

namespace {

// A small study: two laws, short runs, few evaluations.
QStringList smallStudy(const QString& out) {
    return {"study",
            ":paper-table1",
            "--controllers",
            "smc,ctc",
            "--plant",
            "analytic",
            "--duration",
            "0.5",
            "--objective",
            "rms",
            "--seeds",
            "2",
            "--evals-per-gain",
            "5",
            "--validate",
            "3",
            "--stress",
            "2",
            "--budget",
            "maxTorque<=60,chattering<=80",
            "--fronts",
            "40,80",
            "--quiet",
            "--out",
            out};
}

// scenario with the set's changes ("uncertainty.percent=-6.0004 initial.q1=-0.097 ...").
QByteArray withChanges(const QByteArray& scenario, const QString& changes) {
    QJsonObject o = QJsonDocument::fromJson(scenario).object();
    for (const QString& change : changes.split(' ')) {
        const QStringList kv = change.split('=');
        const QStringList path = kv[0].split('.');
        QJsonObject section = o[path[0]].toObject();
        section[path[1]] = kv[1].toDouble();
        o[path[0]] = section;
    }
    return QJsonDocument(o).toJson();
}

}  // namespace

class TestStudy : public QObject {
    Q_OBJECT
  private slots:
    void helpNamesTheCommand() {
        const Result h = slidingarm({"study", "--help"});
        QCOMPARE(h.code, 0);
        QVERIFY2(h.out.startsWith("Usage: slidingarm study"), qPrintable(h.out));
        QVERIFY(slidingarm({"--help"}).out.contains("slidingarm study SCENARIO"));
        QCOMPARE(slidingarm({"study"}).code, 2);
    }

    // The figures of a validation row are those of the tuned law run on that scenario by
    // `slidingarm run`: the study's numbers come from the runs it says.
    void aValidationRowIsWhatRunGives() {
        QTemporaryDir dir;
        const Result r = slidingarm(smallStudy(dir.filePath("s")));
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const CsvTable laws = readCsvTable(dir.filePath("s/laws.csv"));
        const CsvTable searches = readCsvTable(dir.filePath("s/searches.csv"));
        const CsvTable rows = readCsvTable(dir.filePath("s/scenarios.csv"));
        QFile setsFile(dir.filePath("s/sets.csv"));
        QVERIFY(setsFile.open(QIODevice::ReadOnly));
        QStringList validation;
        for (const QByteArray& line : setsFile.readAll().split('\n'))
            if (line.startsWith("validation,"))
                validation << QString::fromUtf8(line).section(',', 2);
        QCOMPARE(validation.size(), 3);
        for (const QString& law : {QString("smc"), QString("ctc")}) {
            // The tuned file is the law's best seed: find its search's task.
            const QByteArray tuned = readAll(dir.filePath("s/tuned/" + law + ".json"));
            QVERIFY(!tuned.isEmpty());
            QString task;
            double best = 1e300;
            for (std::size_t i = 0; i < searches.rows.size(); ++i)
                if (searches.cell(i, "controller") == law && searches.cell(i, "kind") == "seed" &&
                    searches.cell(i, "objective").toDouble() < best) {
                    best = searches.cell(i, "objective").toDouble();
                    task = searches.cell(i, "task");
                }
            for (int v = 0; v < 3; ++v) {
                const QString file =
                    writeScenario(dir, qPrintable(law + QString::number(v) + ".json"),
                                  withChanges(tuned, validation[v]));
                const QString out = dir.filePath("run-" + law + QString::number(v));
                const Result run = slidingarm({"run", file, "--out", out});
                QVERIFY2(run.code == 0, qPrintable(run.err));
                const QJsonArray joints = readJson(out + "/metrics.json")["joints"].toArray();
                std::size_t row = 0;
                while (row < rows.rows.size() &&
                       !(rows.cell(row, "task") == task && rows.cell(row, "set") == "validation" &&
                         rows.cell(row, "scenario") == QString::number(v)))
                    ++row;
                QVERIFY(row < rows.rows.size());
                QCOMPARE(rows.cell(row, "rms1").toDouble(),
                         joints[0].toObject()["rmsError"].toDouble());
                QCOMPARE(rows.cell(row, "rms2").toDouble(),
                         joints[1].toObject()["rmsError"].toDouble());
                QCOMPARE(rows.cell(row, "maxTorque").toDouble(),
                         std::max(joints[0].toObject()["maxTorque"].toDouble(),
                                  joints[1].toObject()["maxTorque"].toDouble()));
            }
        }
        QVERIFY(laws.rows.size() == 2);
        QVERIFY(readAll(dir.filePath("s/report.md"))
                    .startsWith("# Study of :paper-table1\n\n## Verdict"));
    }

    void theOutputDoesNotDependOnJobs() {
        QTemporaryDir dir;
        QVERIFY(slidingarm(smallStudy(dir.filePath("one")) + QStringList{"--jobs", "1"}).code == 0);
        QVERIFY(slidingarm(smallStudy(dir.filePath("two")) + QStringList{"--jobs", "2"}).code == 0);
        for (const char* f : {"report.md", "searches.csv", "scenarios.csv", "front.svg",
                              "front.png", "laws.csv", "study.json", "tuned/smc.json"})
            QVERIFY2(readAll(dir.filePath(QString("one/") + f)) ==
                         readAll(dir.filePath(QString("two/") + f)),
                     f);
    }

    void badInputNamesTheOption_data() {
        QTest::addColumn<QStringList>("extra");
        QTest::addColumn<QString>("message");
        QTest::newRow("envelope") << QStringList{"--envelope", "uncertainty.percent=5"}
                                  << "--envelope";
        QTest::newRow("envelope field")
            << QStringList{"--envelope", "no.field=0..1"} << "unknown field no.field";
        QTest::newRow("a gain") << QStringList{"--envelope", "linear.lambda=1..5"}
                                << "linear.lambda is a gain the study searches for smc";
        QTest::newRow("fronts") << QStringList{"--fronts", "10,-2"} << "--fronts";
        QTest::newRow("converge") << QStringList{"--converge", "0.5"} << "--converge";
        QTest::newRow("level") << QStringList{"--level", "0.7"} << "--level";
        QTest::newRow("shard") << QStringList{"--shard", "3/2"} << "--shard";
        QTest::newRow("seeds") << QStringList{"--seeds", "0"} << "--seeds";
        QTest::newRow("objective") << QStringList{"--objective", "fast"} << "--objective";
        QTest::newRow("steady window")
            << QStringList{"--objective", "steadyRms"} << "needs every run to last past";
    }
    void badInputNamesTheOption() {
        QFETCH(QStringList, extra);
        QFETCH(QString, message);
        QTemporaryDir dir;
        QStringList args = smallStudy(dir.filePath("s"));
        // The later --objective replaces the small study's.
        const qsizetype at = args.indexOf("--objective");
        if (extra.front() == "--objective") args.remove(at, 2);
        const Result r = slidingarm(args + extra);
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains(message), qPrintable(r.err));
        QVERIFY(!QDir(dir.filePath("s")).exists());
    }

    void anInterruptionWritesNothing() {
        QTemporaryDir dir;
        QStringList args = smallStudy(dir.filePath("s"));
        args[args.indexOf("5")] = "10000";  // --evals-per-gain: a search that goes on
        args << "--converge"
             << "100000";
        QProcess p;
        p.start(QStringLiteral(SLIDINGARM_EXE), args);
        QVERIFY(p.waitForReadyRead(60'000));
        QTest::qWait(500);
        ::kill(static_cast<pid_t>(p.processId()), SIGINT);
        QVERIFY(p.waitForFinished(60'000));
        QCOMPARE(p.exitCode(), 130);
        QVERIFY(QString::fromUtf8(p.readAllStandardError()).contains("nothing written"));
        QVERIFY(!QDir(dir.filePath("s")).exists());
    }
};

QTEST_MAIN(TestStudy)
#include "test_study.moc"
