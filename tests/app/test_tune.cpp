// `slidingarm tune` as a user runs it: the tuned file runs to the figures reported, a
// seed reproduces the run whatever --jobs, an unmet budget has its own exit code, an
// interruption keeps the best so far, bad input exits 2 naming it.
#include <QDir>
#include <QJsonArray>
#include <QTest>

#include <signal.h>

#include "CsvTable.h"
#include "RunProgram.h"

namespace {

// A short tuning on the analytic plant: 2 s runs, 40 evaluations unless given.
QStringList shortTune(const QString& out, const QString& evals = "40") {
    return {"tune",    ":paper-table1", "--plant", "analytic", "--duration", "2",
            "--quiet", "--out",         out,       "--evals",  evals};
}

}  // namespace

class TestTune : public QObject {
    Q_OBJECT
  private slots:
    void helpNamesTheCommandAndItsExitCode() {
        const Result h = slidingarm({"tune", "--help"});
        QCOMPARE(h.code, 0);
        QVERIFY2(h.out.startsWith("Usage: slidingarm tune"), qPrintable(h.out));
        QVERIFY(h.out.contains("4 some law met the budget at no evaluated point"));
        QVERIFY(slidingarm({"--help"}).out.contains("slidingarm tune SCENARIO --budget"));
        QCOMPARE(slidingarm({"tune"}).code, 2);  // no SCENARIO
    }

    void theTunedFileRunsToTheReportedFigures() {
        QTemporaryDir dir;
        // One training scenario, the preset itself (its uncertainty is 10 %).
        const Result r = slidingarm(shortTune(dir.filePath("t")) +
                                    QStringList{"--controllers", "ctc,nftsmc", "--budget",
                                                "maxTorque<=40,chattering<=30", "--train",
                                                "uncertainty.percent=10", "--objective", "iae"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        for (const QString& name : {QString("ctc"), QString("nftsmc")}) {
            const QString tuned = dir.filePath("t/tuned/" + name + ".json");
            const Result run = slidingarm({"run", tuned, "--out", dir.filePath("run-" + name)});
            QVERIFY2(run.code == 0, qPrintable(run.err));
            const QJsonArray joints =
                readJson(dir.filePath("run-" + name + "/metrics.json"))["joints"].toArray();
            const CsvTable fair = readCsvTable(dir.filePath("t/fair-table.csv"));
            std::size_t row = 0;
            while (row < fair.rows.size() &&
                   !(fair.cell(row, "controller") == name && fair.cell(row, "gains") == "tuned" &&
                     fair.cell(row, "set") == "training"))
                ++row;
            QVERIFY(row < fair.rows.size());
            const double iae1 = joints[0].toObject()["iae"].toDouble();
            const double iae2 = joints[1].toObject()["iae"].toDouble();
            QCOMPARE(fair.cell(row, "objective").toDouble(), 0.5 * (iae1 + iae2));
            QCOMPARE(fair.cell(row, "rmsError1").toDouble(),
                     joints[0].toObject()["rmsError"].toDouble());
            const double tau = std::max(joints[0].toObject()["maxTorque"].toDouble(),
                                        joints[1].toObject()["maxTorque"].toDouble());
            QCOMPARE(fair.cell(row, "maxTorque").toDouble(), tau);
            QVERIFY(tau <= 40.0);
            QCOMPARE(fair.cell(row, "budgetMet"), QString("1"));
            // The file is the law with its tuned gains; tuning.csv's best row has them.
            const QJsonObject s = readJson(tuned);
            QCOMPARE(s["controller"].toObject()["kind"].toString(), name);
        }
        // Every evaluation is a row; the hand-tuned point comes first.
        const CsvTable rows = readCsvTable(dir.filePath("t/tuning.csv"));
        QVERIFY(rows.rows.size() <= 80);
        QCOMPARE(rows.cell(0, "evaluation"), QString("0"));
        QCOMPARE(rows.cell(0, "ctc.kp").toDouble(), 52.0);
        QVERIFY(readAll(dir.filePath("t/convergence.svg")).startsWith("<svg"));
        QVERIFY(readAll(dir.filePath("t/fair-table.md")).contains("## Validation"));
    }

    void aSeedReproducesTheRunWhateverTheJobs() {
        QTemporaryDir dir;
        const QStringList args{"--controllers", "nftsmc-t2,sta", "--budget",
                               "maxTorque<=60", "--seed",        "3"};
        const Result a =
            slidingarm(shortTune(dir.filePath("a")) + args + QStringList{"--jobs", "1"});
        const Result b =
            slidingarm(shortTune(dir.filePath("b")) + args + QStringList{"--jobs", "2"});
        QVERIFY2(a.code == 0 && b.code == 0, qPrintable(a.err + b.err));
        for (const char* f : {"tuning.csv", "fair-table.csv", "tuned/sta.json"})
            QVERIFY2(readAll(dir.filePath(QString("a/") + f)) ==
                         readAll(dir.filePath(QString("b/") + f)),
                     f);
    }

    void anUnmetBudgetSaysSoAndExits4() {
        QTemporaryDir dir;
        const Result r =
            slidingarm(shortTune(dir.filePath("u"), "10") +
                       QStringList{"--controllers", "smc", "--budget", "maxTorque<=0.001"});
        QCOMPARE(r.code, 4);
        QVERIFY2(r.err.contains("smc met the budget maxTorque<=0.001 at none of its 10 evaluated "
                                "points; wrote the closest one"),
                 qPrintable(r.err));
        QVERIFY(QFile::exists(dir.filePath("u/tuned/smc.json")));
        QVERIFY(readAll(dir.filePath("u/fair-table.md")).contains("| smc | 10 |"));
    }

    void anInterruptionKeepsTheBestSoFar() {
        QTemporaryDir dir;
        QProcess p;
        p.start(QStringLiteral(SLIDINGARM_EXE),
                {"tune", ":paper-table1", "--plant", "analytic", "--duration", "2", "--quiet",
                 "--controllers", "ctc,smc", "--budget", "maxTorque<=40", "--evals", "1000000",
                 "--out", dir.filePath("i")});
        QVERIFY(p.waitForReadyRead(60'000));  // the first line: the search has started
        QTest::qWait(700);
        ::kill(static_cast<pid_t>(p.processId()), SIGINT);
        QVERIFY(p.waitForFinished(60'000));
        QCOMPARE(p.exitCode(), 130);
        QVERIFY(QFile::exists(dir.filePath("i/tuned/ctc.json")));
        QVERIFY(!QFile::exists(dir.filePath("i/tuned/smc.json")));  // never started
        QVERIFY(readAll(dir.filePath("i/fair-table.md")).contains("**Interrupted**"));
        QVERIFY(readCsvTable(dir.filePath("i/tuning.csv")).rows.size() >= 1);
        QVERIFY(slidingarm({"run", dir.filePath("i/tuned/ctc.json"), "--duration", "0.1", "--out",
                            dir.filePath("i/run")})
                    .code == 0);
    }

    void badInputExits2NamingIt_data() {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("evals");
        QTest::addColumn<QString>("named");
        const QStringList budget{"--budget", "maxTorque<=40"};
        const auto row = [](const char* name, const QStringList& args, const QString& named,
                            const QString& evals = "40") {
            QTest::newRow(name) << args << evals << named;
        };
        row("unknown metric", {"--budget", "maxTorque<=40,chatter<=3"},
            "--budget = maxTorque<=40,chatter<=3: 'chatter<=3': unknown metric 'chatter'");
        row("no budget", {}, "--budget");
        row("zero limit", {"--budget", "maxTorque<=0"},
            "the limit must be a finite number greater than 0");
        row("evals 0", budget, "--evals = 0: must be a whole number in [1, 1000000]", "0");
        row("evals x", budget, "--evals = x", "x");
        row("seed", budget + QStringList{"--seed", "-1"}, "--seed = -1");
        row("jobs", budget + QStringList{"--jobs", "2000"}, "--jobs = 2000");
        row("objective", budget + QStringList{"--objective", "mse"},
            "--objective = mse: must be rms, iae or itae");
        row("aggregate", budget + QStringList{"--aggregate", "median"},
            "--aggregate = median: must be mean or max");
        row("train field", budget + QStringList{"--train", "foo.bar=1"}, "unknown field 'foo.bar'");
        row("train value", budget + QStringList{"--train", "initial.q1=1,y"},
            "'y' is not a number");
        row("validate refused", budget + QStringList{"--validate", "uncertainty.percent=0,-100"},
            "uncertainty.percent = -100: must lie in");
        // The file's rules for every value: no fraction for a whole number, no field twice.
        row("train fraction", budget + QStringList{"--train", "plant.substeps=1,1.5"},
            "plant.substeps = 1.5: must be a whole number");
        row("train twice", budget + QStringList{"--train", "initial.q1=0;initial.q1=1"},
            "names initial.q1 twice");
        row("controller", budget + QStringList{"--controllers", "pid"}, "unknown controller pid");
    }
    void badInputExits2NamingIt() {
        QFETCH(QStringList, args);
        QFETCH(QString, evals);
        QFETCH(QString, named);
        QTemporaryDir dir;
        const Result r = slidingarm(shortTune(dir.filePath("bad"), evals) + args);
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains(named), qPrintable(r.err));
        QVERIFY(!QFile::exists(dir.filePath("bad")));  // nothing written
    }
};

QTEST_GUILESS_MAIN(TestTune)
#include "test_tune.moc"
