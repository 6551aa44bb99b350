// `slidingarm tune` as a user runs it: the tuned file runs to the figures reported, a
// seed reproduces the run whatever --jobs, an unmet budget has its own exit code, an
// interruption writes nothing or, asked, a result marked partial beside the finished
// one, tuned/ holds the laws of its result, the output is checked before the search,
// bad input exits 2 naming it.
#include <QDir>
#include <QDirIterator>
#include <QJsonArray>
#include <QTest>

#include <signal.h>

#include <map>

#include "CsvTable.h"
#include "RunProgram.h"
#include "TinyDisk.h"

namespace {

// A short tuning on the analytic plant: 2 s runs, 40 evaluations unless given.
QStringList shortTune(const QString& out, const QString& evals = "40") {
    return {"tune",    ":paper-table1", "--plant", "analytic", "--duration", "2",
            "--quiet", "--out",         out,       "--evals",  evals};
}

// A search that runs until a signal stops it: ctc first, then smc.
QStringList endlessTune(const QString& out) {
    return {"tune",    ":paper-table1", "--plant",       "analytic", "--duration",
            "0.5",     "--quiet",       "--out",         out,        "--controllers",
            "ctc,smc", "--budget",      "maxTorque<=40", "--evals",  "1000000"};
}

// Starts `slidingarm args`, sends sig `afterMs` after its first line (the search has
// started), and waits for the end.
Result interrupted(const QStringList& args, int afterMs, int sig = SIGINT) {
    QProcess p;
    p.start(QStringLiteral(SLIDINGARM_EXE), args);
    if (!p.waitForReadyRead(60'000)) return {};
    QTest::qWait(afterMs);
    ::kill(static_cast<pid_t>(p.processId()), sig);
    if (!p.waitForFinished(60'000)) return {};
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1,
            QString::fromUtf8(p.readAllStandardOutput()),
            QString::fromUtf8(p.readAllStandardError())};
}

// Every file under dir (hidden ones too: a leftover temporary shows) with its bytes.
std::map<QString, QByteArray> filesUnder(const QString& dir) {
    std::map<QString, QByteArray> files;
    QDirIterator it(dir, QDir::Files | QDir::Hidden, QDirIterator::Subdirectories);
    while (it.hasNext()) {
        const QString path = it.next();
        files[QDir(dir).relativeFilePath(path)] = readAll(path);
    }
    return files;
}

QStringList namesIn(const std::map<QString, QByteArray>& files) {
    QStringList names;
    for (const auto& [name, bytes] : files) names << name;
    return names;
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

    // An interrupted tune leaves the finished result in the same folder as it was.
    void anInterruptionWritesNothingByDefault() {
        QTemporaryDir dir;
        const QString out = dir.filePath("i");
        QCOMPARE(slidingarm(shortTune(out, "5") +
                            QStringList{"--controllers", "ctc,smc", "--budget", "maxTorque<=40"})
                     .code,
                 0);
        const auto finished = filesUnder(out);
        const Result r = interrupted(endlessTune(out), 700);
        QCOMPARE(r.code, 130);
        QVERIFY2(r.err.contains(":paper-table1: interrupted by SIGINT during ctc ("),
                 qPrintable(r.err));
        QVERIFY2(r.err.contains("; not started: smc; nothing written (--keep-partial keeps the "
                                "best points so far)"),
                 qPrintable(r.err));
        QVERIFY2(!r.out.contains("wrote"), qPrintable(r.out));
        QVERIFY(filesUnder(out) == finished);
    }

    // --keep-partial: the best points so far under names of their own, marked partial,
    // beside the finished result, which stays as it was.
    void aKeptInterruptionIsMarkedPartial() {
        QTemporaryDir dir;
        const QString out = dir.filePath("i");
        QCOMPARE(slidingarm(shortTune(out, "5") +
                            QStringList{"--controllers", "ctc,smc", "--budget", "maxTorque<=40"})
                     .code,
                 0);
        const auto finished = filesUnder(out);
        const Result r = interrupted(endlessTune(out) + QStringList{"--keep-partial"}, 700);
        QCOMPARE(r.code, 130);
        QVERIFY2(r.err.contains("interrupted by SIGINT during ctc (") &&
                     r.err.contains("; wrote the best points so far as a partial result "
                                    "(tune.partial.json)"),
                 qPrintable(r.err));
        QVERIFY2(r.out.contains("0 of 2 controllers tuned in ") &&
                     r.out.contains(", then interrupted; wrote " + out +
                                    " (fair-table.partial.md, tuning.partial.csv, "
                                    "tuned.partial/ctc.json)"),
                 qPrintable(r.out));
        auto now = filesUnder(out);
        for (const auto& [name, bytes] : finished) {
            QVERIFY2(now[name] == bytes, qPrintable(name));
            now.erase(name);
        }
        QCOMPARE(namesIn(now), QStringList({"convergence.partial.csv", "convergence.partial.svg",
                                            "fair-table.partial.csv", "fair-table.partial.md",
                                            "tune.partial.json", "tuned.partial/ctc.json",
                                            "tuning.partial.csv"}));
        QVERIFY(
            now["fair-table.partial.md"].contains("**Interrupted** by SIGINT, a partial result"));
        QVERIFY(now["fair-table.partial.md"].contains("Not started: smc."));
        const QJsonObject record = readJson(out + "/tune.partial.json");
        QCOMPARE(record["status"].toString(), QString("partial"));
        QCOMPARE(record["interruptedBy"].toString(), QString("SIGINT"));
        const QJsonArray laws = record["laws"].toArray();
        QCOMPARE(laws[0].toObject()["search"].toString(), QString("interrupted"));
        QCOMPARE(laws[1].toObject()["search"].toString(), QString("not started"));
        QVERIFY(readCsvTable(out + "/tuning.partial.csv").rows.size() >= 1);
        QVERIFY(readJson(out + "/tuned.partial/ctc.json")["description"].toString().contains(
            "partial: the best of"));
        QVERIFY(slidingarm({"run", out + "/tuned.partial/ctc.json", "--duration", "0.1", "--out",
                            dir.filePath("run")})
                    .code == 0);
    }

    // tuned/ holds the laws of the result beside it: a law the last tune listed and this
    // one does not goes with the commit; a file the command did not write stays.
    void tunedHoldsTheLawsOfItsResult() {
        QTemporaryDir dir;
        const QString out = dir.filePath("t");
        const QStringList budget{"--budget", "maxTorque<=40"};
        QCOMPARE(
            slidingarm(shortTune(out, "3") + budget + QStringList{"--controllers", "ctc,smc"}).code,
            0);
        QFile mine(out + "/tuned/mine.json");
        QVERIFY(mine.open(QIODevice::WriteOnly));
        mine.write("{}\n");
        mine.close();
        const Result r =
            slidingarm(shortTune(out, "3") + budget + QStringList{"--controllers", "ctc"});
        QCOMPARE(r.code, 0);
        QVERIFY2(r.out.contains("wrote " + out + " (fair-table.md, tuning.csv, tuned/ctc.json)"),
                 qPrintable(r.out));
        QCOMPARE(QDir(out + "/tuned").entryList(QDir::Files | QDir::Hidden),
                 QStringList({"ctc.json", "mine.json"}));
        const QJsonArray files = readJson(out + "/tune.json")["files"].toArray();
        QVERIFY(files.contains(QString("tuned/ctc.json")));
        QVERIFY(!files.contains(QString("tuned/smc.json")));
        QCOMPARE(readAll(out + "/tuned/mine.json"), QByteArray("{}\n"));
    }

    // Nothing the search found is lost to an output that cannot be written: the checks
    // come before it, with nothing run.
    void theOutputIsCheckedBeforeTheSearch_data() {
        QTest::addColumn<QString>("out");
        QTest::addColumn<QString>("file");    // made a file, relative to the temporary dir
        QTest::addColumn<QString>("folder");  // made a folder
        QTest::addColumn<QString>("named");
        QTest::newRow("under a file") << "f/out"
                                      << "f"
                                      << ""
                                      << "f/out: cannot create the directory";
        QTest::newRow("a file") << "f"
                                << "f"
                                << ""
                                << "f: cannot create the directory";
        QTest::newRow("tuned/ a file") << "o"
                                       << "o/tuned"
                                       << ""
                                       << "o/tuned: not a directory";
        QTest::newRow("a table a folder") << "o"
                                          << ""
                                          << "o/fair-table.md"
                                          << "o/fair-table.md: Is a directory";
        QTest::newRow("a tuned file a folder") << "o"
                                               << ""
                                               << "o/tuned/ctc.json"
                                               << "o/tuned/ctc.json: Is a directory";
    }
    void theOutputIsCheckedBeforeTheSearch() {
        QFETCH(QString, out);
        QFETCH(QString, file);
        QFETCH(QString, folder);
        QFETCH(QString, named);
        QTemporaryDir dir;
        if (!file.isEmpty()) {
            QVERIFY(QDir().mkpath(QFileInfo(dir.filePath(file)).path()));
            QFile f(dir.filePath(file));
            QVERIFY(f.open(QIODevice::WriteOnly));
        }
        if (!folder.isEmpty()) QVERIFY(QDir().mkpath(dir.filePath(folder)));
        const Result r =
            slidingarm(shortTune(dir.filePath(out), "20") +
                       QStringList{"--controllers", "ctc", "--budget", "maxTorque<=40"});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains(dir.filePath(named)), qPrintable(r.err));
        QCOMPARE(r.err.count('\n'), 1);
        QVERIFY2(r.out.isEmpty(), qPrintable(r.out));  // no search began
    }

    void aReadOnlyOutputIsRefusedFirst() {
        sa::test::TinyDisk disk(256);
        if (!disk.valid() || !disk.makeReadOnly()) QSKIP("needs a tmpfs mount (root)");
        const Result r =
            slidingarm(shortTune(disk.path(), "20") +
                       QStringList{"--controllers", "ctc", "--budget", "maxTorque<=40"});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains(disk.path() + ": Read-only file system"), qPrintable(r.err));
        QVERIFY2(r.out.isEmpty(), qPrintable(r.out));
    }

    // Whatever the last lines say was written, was: a signal before the first point
    // leaves nothing, not even the folder, with --keep-partial too.
    void anInterruptionBeforeTheFirstPointWritesNothing_data() {
        QTest::addColumn<QStringList>("extra");
        QTest::addColumn<int>("sig");
        QTest::newRow("SIGINT") << QStringList{} << SIGINT;
        QTest::newRow("SIGTERM, keep partial") << QStringList{"--keep-partial"} << SIGTERM;
    }
    void anInterruptionBeforeTheFirstPointWritesNothing() {
        QFETCH(QStringList, extra);
        QFETCH(int, sig);
        QTemporaryDir dir;
        const QString out = dir.filePath("new/i");
        // 20,000 s runs: the signal lands in the hand-tuned gains' first runs.
        QStringList args = endlessTune(out) + extra;
        args[args.indexOf("--duration") + 1] = "20000";
        const Result r = interrupted(args, 0, sig);
        QCOMPARE(r.code, 128 + sig);
        const QString name = sig == SIGINT ? "SIGINT" : "SIGTERM";
        QVERIFY2(r.err.contains(":paper-table1: interrupted by " + name +
                                " before the first evaluation; nothing written\n"),
                 qPrintable(r.err));
        QVERIFY2(!r.out.contains("tuned in") && !r.out.contains("wrote"), qPrintable(r.out));
        QVERIFY(!QFileInfo::exists(dir.filePath("new")));  // the folders it made are gone
    }

    // The header says what will run: the training set's own durations, not the base's.
    void theHeaderSaysHowLongTheRunsAre() {
        QTemporaryDir dir;
        const Result r = slidingarm(shortTune(dir.filePath("d"), "2") +
                                    QStringList{"--controllers", "ctc", "--budget", "maxTorque<=40",
                                                "--train", "loop.duration=0.5,2"});
        QCOMPARE(r.code, 0);
        QVERIFY2(r.out.contains("x 2 training scenarios (0.5 to 2 s), 6 validation scenarios "
                                "(2 s each)"),
                 qPrintable(r.out));
        QVERIFY(readAll(dir.filePath("d/fair-table.md"))
                    .contains("plant analytic, training 0.5 to 2 s at 1000 Hz, validation 2 s at "
                              "1000 Hz. Objective"));
    }

    // A set's other control fields count in the fair table as in the search: the hand-tuned
    // training row is the search's first point (the bound a0 of eq. (8), read by smc).
    void theHandRowIsTheSearchsFirstPoint() {
        QTemporaryDir dir;
        const Result r = slidingarm(shortTune(dir.filePath("h"), "2") +
                                    QStringList{"--controllers", "smc", "--budget",
                                                "maxTorque<=100", "--train", "reaching.a0=0,20"});
        QCOMPARE(r.code, 0);
        const CsvTable fair = readCsvTable(dir.filePath("h/fair-table.csv"));
        QCOMPARE(fair.cell(0, "gains") + fair.cell(0, "set"), QString("handtraining"));
        const CsvTable rows = readCsvTable(dir.filePath("h/tuning.csv"));
        QCOMPARE(rows.cell(0, "evaluation"), QString("0"));
        QCOMPARE(fair.cell(0, "objective"), rows.cell(0, "objective"));
    }

    // By default a point whose runs break the budget stops there: overBudget in tuning.csv,
    // no objective, its budget value a lower bound above the limit. --full-runs runs every
    // point to its end.
    void anOverBudgetPointStopsUnlessFullRuns() {
        QTemporaryDir dir;
        const QStringList args{"--controllers", "smc", "--budget", "maxTorque<=25"};
        QCOMPARE(slidingarm(shortTune(dir.filePath("s"), "20") + args).code, 0);
        QCOMPARE(
            slidingarm(shortTune(dir.filePath("f"), "20") + args + QStringList{"--full-runs"}).code,
            0);
        const CsvTable stopped = readCsvTable(dir.filePath("s/tuning.csv"));
        const CsvTable full = readCsvTable(dir.filePath("f/tuning.csv"));
        int over = 0;
        for (std::size_t i = 0; i < stopped.rows.size(); ++i) {
            if (stopped.cell(i, "status") != "overBudget") continue;
            ++over;
            QVERIFY(stopped.cell(i, "objective").isEmpty());
            QVERIFY(stopped.cell(i, "maxTorque").toDouble() > 25.0);
            QCOMPARE(stopped.cell(i, "feasible"), QString("0"));
            QVERIFY(stopped.cell(i, "note").contains("maxTorque of joint"));
        }
        QVERIFY(over > 0);
        for (std::size_t i = 0; i < full.rows.size(); ++i)
            QVERIFY(full.cell(i, "status") != "overBudget");
        QVERIFY(readAll(dir.filePath("s/fair-table.md")).contains("a run stops at the step"));
        QVERIFY(readAll(dir.filePath("f/fair-table.md")).contains("every run to its end"));
    }

    // --converge ends a search that stops improving before its cap, and says so.
    void aConvergedSearchSaysSo() {
        QTemporaryDir dir;
        const Result r = slidingarm(shortTune(dir.filePath("c"), "200") +
                                    QStringList{"--controllers", "ctc", "--budget", "maxTorque<=40",
                                                "--converge", "5,0.5"});
        QCOMPARE(r.code, 0);
        const CsvTable rows = readCsvTable(dir.filePath("c/tuning.csv"));
        QVERIFY(rows.rows.size() < 200);
        QVERIFY2(r.out.contains("evaluations (converged)"), qPrintable(r.out));
        QVERIFY(readAll(dir.filePath("c/fair-table.md"))
                    .contains(QString("| ctc | %1 (converged) |").arg(rows.rows.size()).toUtf8()));
        const QJsonObject record = readJson(dir.filePath("c/tune.json"));
        QCOMPARE(record["laws"].toArray()[0].toObject()["converged"].toBool(), true);
        QCOMPARE(record["convergenceWindow"].toInt(), 5);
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
            "--objective = mse: must be rms, steadyRms, iae or itae");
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
        // The search sets the gains it tunes at every point: a set's values would go unused.
        row("train searched gain",
            budget + QStringList{"--controllers", "smc,ctc", "--train", "ctc.kp=10,20"},
            "--train = ctc.kp=10,20: ctc.kp is a gain the tuning searches for ctc; a set cannot "
            "change it");
        row("validate searched gain", budget + QStringList{"--validate", "reaching.k01=1"},
            "is a gain the tuning searches for");
        row("converge 0", budget + QStringList{"--converge", "0"},
            "--converge = 0: must be W[,TOL]");
        row("converge tolerance", budget + QStringList{"--converge", "10,-1"},
            "--converge = 10,-1: the tolerance TOL must be a finite number >= 0");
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
