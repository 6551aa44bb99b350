// Faults of a headless run, through the built `slidingarm`: SIGINT and SIGTERM
// mid-run (nothing written by default, files of an earlier run untouched;
// --keep-partial writes what it has under names marked partial), and outputs
// that cannot be written (full disk, read-only folder, a folder that cannot be
// made): exit code 1, a message, the existing files intact.
#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <csignal>

#include <unistd.h>

#include "TinyDisk.h"
#include "control/ControllerRegistry.h"

namespace {

using sa::test::TinyDisk;

QByteArray readAll(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

void writeFile(const QString& path, const QByteArray& bytes) {
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    QCOMPARE(f.write(bytes), bytes.size());
}

// Every entry of dir, hidden ones too: a leftover temporary file shows here.
QStringList entries(const QString& dir) {
    return QDir(dir).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot, QDir::Name);
}

// A scenario that runs for minutes: a signal surely lands mid-run.
const QByteArray kLong = R"({"loop": {"duration": 20000}, "plant": {"kind": "analytic"},
                            "controller": {"kind": "nftsmc"}})";

struct Outcome {
    QProcess::ExitStatus status = QProcess::CrashExit;
    int code = -1;
    QString out, err;
};

// Starts `slidingarm args`, waits for its first line (printed once the run
// started and the handlers are in place), sends `sig`, waits for the end.
Outcome interrupt(const QStringList& args, int sig) {
    QProcess p;
    p.start(QStringLiteral(SLIDINGARM_EXE), args);
    Outcome o;
    if (!p.waitForStarted()) return o;
    while (!p.canReadLine())
        if (!p.waitForReadyRead(60'000)) return o;
    ::kill(static_cast<pid_t>(p.processId()), sig);
    if (!p.waitForFinished(60'000)) {
        p.kill();
        p.waitForFinished();
        return o;
    }
    o.status = p.exitStatus();
    o.code = p.exitCode();
    o.out = QString::fromUtf8(p.readAllStandardOutput());
    o.err = QString::fromUtf8(p.readAllStandardError());
    return o;
}

// As interrupt(), with the write held by the test hook: a first SIGINT stops the run, a
// second comes once the files are staged under their hidden temporary names.
Outcome interruptDuringTheWrite(const QStringList& args, int firstSignalAfterMs = 0) {
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("SLIDINGARM_TEST_WRITE_PAUSE", "60");
    p.setProcessEnvironment(env);
    p.start(QStringLiteral(SLIDINGARM_EXE), args);
    Outcome o;
    if (!p.waitForStarted()) return o;
    while (!p.canReadLine())
        if (!p.waitForReadyRead(60'000)) return o;
    const auto pid = static_cast<pid_t>(p.processId());
    if (firstSignalAfterMs > 0) QTest::qWait(firstSignalAfterMs);
    ::kill(pid, SIGINT);
    p.setReadChannel(QProcess::StandardError);
    QByteArray err;
    while (!err.contains("test hook: the write waits")) {
        if (!p.waitForReadyRead(60'000)) return o;
        err += p.readAllStandardError();
    }
    ::kill(pid, SIGINT);
    if (!p.waitForFinished(60'000)) {
        p.kill();
        p.waitForFinished();
        return o;
    }
    o.status = p.exitStatus();
    o.code = p.exitCode();
    o.out = QString::fromUtf8(p.readAllStandardOutput());
    o.err = QString::fromUtf8(err + p.readAllStandardError());
    return o;
}

Outcome runToEnd(const QStringList& args) {
    QProcess p;
    p.start(QStringLiteral(SLIDINGARM_EXE), args);
    Outcome o;
    if (!p.waitForFinished(300'000)) return o;
    o.status = p.exitStatus();
    o.code = p.exitCode();
    o.out = QString::fromUtf8(p.readAllStandardOutput());
    o.err = QString::fromUtf8(p.readAllStandardError());
    return o;
}

}  // namespace

class TestCliFaults : public QObject {
    Q_OBJECT
  private slots:
    void interruptedRunWritesNothing_data() {
        QTest::addColumn<int>("sig");
        QTest::newRow("SIGINT") << SIGINT;
        QTest::newRow("SIGTERM") << SIGTERM;
    }
    void interruptedRunWritesNothing() {
        QFETCH(int, sig);
        QTemporaryDir dir;
        writeFile(dir.filePath("long.json"), kLong);
        // An earlier, whole run's files: an interrupted run must not touch them.
        QVERIFY(QDir(dir.path()).mkdir("out"));
        writeFile(dir.filePath("out/trajectory.csv"), "earlier run\n");
        writeFile(dir.filePath("out/metrics.json"), "{\"earlier\": true}\n");
        const Outcome o =
            interrupt({"run", dir.filePath("long.json"), "--out", dir.filePath("out")}, sig);
        QCOMPARE(o.status, QProcess::NormalExit);  // ended by itself, not by the signal
        QCOMPARE(o.code, 128 + sig);
        QVERIFY2(o.err.contains(sig == SIGINT ? "interrupted by SIGINT at t = "
                                              : "interrupted by SIGTERM at t = "),
                 qPrintable(o.err));
        QVERIFY2(o.err.contains("nothing written"), qPrintable(o.err));
        QCOMPARE(o.err.count('\n'), 1);
        QCOMPARE(entries(dir.filePath("out")), QStringList({"metrics.json", "trajectory.csv"}));
        QCOMPARE(readAll(dir.filePath("out/trajectory.csv")), QByteArray("earlier run\n"));
        QCOMPARE(readAll(dir.filePath("out/metrics.json")), QByteArray("{\"earlier\": true}\n"));

        // Into folders that did not exist: nothing is left behind, not even the folders.
        const Outcome fresh =
            interrupt({"run", dir.filePath("long.json"), "--out", dir.filePath("new/deeper")}, sig);
        QCOMPARE(fresh.code, 128 + sig);
        QVERIFY(!QFileInfo::exists(dir.filePath("new")));
    }

    void keepPartialWritesMarkedFiles() {
        QTemporaryDir dir;
        writeFile(dir.filePath("long.json"), kLong);
        QVERIFY(QDir(dir.path()).mkdir("out"));
        writeFile(dir.filePath("out/trajectory.csv"), "earlier run\n");
        const Outcome o = interrupt(
            {"run", dir.filePath("long.json"), "--out", dir.filePath("out"), "--keep-partial"},
            SIGINT);
        QCOMPARE(o.status, QProcess::NormalExit);
        QCOMPARE(o.code, 130);
        QVERIFY2(o.err.contains("wrote trajectory.partial.csv and metrics.partial.json"),
                 qPrintable(o.err));
        QCOMPARE(entries(dir.filePath("out")),
                 QStringList({"metrics.partial.json", "trajectory.csv", "trajectory.partial.csv"}));
        QCOMPARE(readAll(dir.filePath("out/trajectory.csv")), QByteArray("earlier run\n"));

        const QJsonObject m =
            QJsonDocument::fromJson(readAll(dir.filePath("out/metrics.partial.json"))).object();
        QCOMPARE(m["status"].toString(), QString("partial"));
        QVERIFY2(m["message"].toString().startsWith("interrupted by SIGINT at t = "),
                 qPrintable(m["message"].toString()));
        const qint64 steps = m["steps"].toInteger();
        QVERIFY(steps >= 0 && steps < m["totalSteps"].toInteger());
        // Every row the metrics count is in the CSV, whole: 23 cells, the last
        // row's time one period before the time reached.
        const QList<QByteArray> lines =
            readAll(dir.filePath("out/trajectory.partial.csv")).split('\n');
        QVERIFY(lines.size() >= 2);
        QCOMPARE(lines.back(), QByteArray());  // ends with a newline
        QCOMPARE(qint64(lines.size()) - 2, steps);
        if (steps > 0) {
            const QList<QByteArray> last = lines[lines.size() - 2].split(',');
            QCOMPARE(last.size(), 23);
            QVERIFY(qAbs(last[0].toDouble() + 1e-3 - m["time"].toDouble()) < 1e-9);
        }
    }

    void interruptedCompare() {
        QTemporaryDir dir;
        writeFile(dir.filePath("long.json"), kLong);
        const QString out = dir.filePath("out");
        const Outcome o = interrupt({"compare", dir.filePath("long.json"), "--out", out}, SIGINT);
        QCOMPARE(o.status, QProcess::NormalExit);
        QCOMPARE(o.code, 130);
        QVERIFY2(o.err.contains("nothing written"), qPrintable(o.err));
        QVERIFY(entries(out).isEmpty());

        const Outcome k = interrupt(
            {"compare", dir.filePath("long.json"), "--out", out, "--keep-partial"}, SIGTERM);
        QCOMPARE(k.status, QProcess::NormalExit);
        QCOMPARE(k.code, 143);
        QCOMPARE(entries(out), QStringList({"comparison.partial.csv", "comparison.partial.md"}));
        const QList<QByteArray> rows = readAll(out + "/comparison.partial.csv").split('\n');
        const auto joints = qsizetype(2 * sa::allControllers().size());
        QCOMPARE(rows.size(), 1 + joints + 1);  // header, 2 joints per controller, final newline
        for (qsizetype i = 1; i <= joints; ++i) {
            const QByteArray status = rows[i].split(',').value(2);
            // Cut short, or never started (empty cells): never "finished".
            QVERIFY2(status == "partial" || status == "not-run", rows[i].constData());
            if (status == "not-run") QVERIFY(rows[i].endsWith(",,,,,,"));
        }
    }

    // A signal while the result is being written is only noted: the write finishes, the
    // partial result is there whole, and no hidden temporary file is left. A test hook
    // (SLIDINGARM_TEST_WRITE_PAUSE) holds the write, its files staged, until the signal comes.
    void signalDuringTheWrite_data() {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QStringList>("written");
        QTest::newRow("run") << QStringList{"run", "--keep-partial"}
                             << QStringList{"metrics.partial.json", "trajectory.partial.csv"};
        QTest::newRow("sweep") << QStringList{"sweep",
                                              "--keep-partial",
                                              "--quiet",
                                              "--controllers",
                                              "nftsmc",
                                              "--vary",
                                              "uncertainty.percent=0:10:2"}
                               << QStringList{"sweep.partial.csv", "sweep.partial.json"};
        QTest::newRow("compare") << QStringList{"compare", "--keep-partial", "--controllers",
                                                "smc,sta"}
                                 << QStringList{"comparison.partial.csv", "comparison.partial.md"};
    }
    void signalDuringTheWrite() {
        QFETCH(QStringList, args);
        QFETCH(QStringList, written);
        QTemporaryDir dir;
        writeFile(dir.filePath("long.json"), kLong);
        const QString out = dir.filePath("out");
        args.insert(1, dir.filePath("long.json"));
        const Outcome o = interruptDuringTheWrite(args + QStringList{"--out", out});
        QCOMPARE(o.status, QProcess::NormalExit);
        QCOMPARE(o.code, 130);
        QCOMPARE(entries(out), written);
    }

    // tune does not hold signals while it writes: the second one ends it at once, and the
    // handler removes the staged files first.
    void aSignalDuringTuneWriteIsOnlyNoted() {
        // As run, sweep and compare: once tune writes its (here partial) result, a second
        // signal is noted and the files come out whole, with no hidden temporary left.
        QTemporaryDir dir;
        const QString out = dir.filePath("out");
        const Outcome o = interruptDuringTheWrite(
            {"tune", ":paper-table1", "--plant", "analytic", "--duration", "2", "--quiet",
             "--controllers", "ctc", "--budget", "maxTorque<=40", "--evals", "1000000",
             "--keep-partial", "--out", out},
            1500);  // past the first evaluations (each ~10 ms): a tune stopped before them
                    // writes nothing, not even a partial result
        QCOMPARE(o.status, QProcess::NormalExit);
        QCOMPARE(o.code, 130);
        QStringList hidden;
        for (QDirIterator it(out, QDir::Files | QDir::Hidden, QDirIterator::Subdirectories);
             it.hasNext();)
            if (const QString name = it.nextFileInfo().fileName(); name.startsWith('.'))
                hidden << name;
        QVERIFY2(hidden.isEmpty(), qPrintable(hidden.join(' ')));
        QVERIFY(QFile::exists(out + "/fair-table.partial.md"));
        QVERIFY(QFile::exists(out + "/tuned.partial/ctc.json"));
        QVERIFY(!QFile::exists(out + "/fair-table.md"));  // a partial never passes for whole
    }

    // Two signals at once: the second comes while the run stops (the process then ends at
    // once) or once the write has begun (it is only noted). Either way the process ends
    // promptly and no hidden temporary file is left; what is there is whole.
    void twoSignalsAtOnce_data() {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QStringList>("written");
        QTest::newRow("run") << QStringList{"run", "--keep-partial"}
                             << QStringList{"metrics.partial.json", "trajectory.partial.csv"};
        QTest::newRow("run, nothing kept") << QStringList{"run"} << QStringList{};
        QTest::newRow("sweep") << QStringList{"sweep",
                                              "--keep-partial",
                                              "--quiet",
                                              "--controllers",
                                              "nftsmc",
                                              "--vary",
                                              "uncertainty.percent=0:10:2"}
                               << QStringList{"sweep.partial.csv", "sweep.partial.json"};
    }
    void twoSignalsAtOnce() {
        QFETCH(QStringList, args);
        QFETCH(QStringList, written);
        QTemporaryDir dir;
        writeFile(dir.filePath("long.json"), kLong);
        const QString out = dir.filePath("out");
        args.insert(1, dir.filePath("long.json"));
        args << "--out" << out;
        QProcess p;
        p.start(QStringLiteral(SLIDINGARM_EXE), args);
        QVERIFY(p.waitForStarted());
        while (!p.canReadLine()) QVERIFY(p.waitForReadyRead(60'000));
        QTest::qWait(300);  // rows in the CSV
        const auto pid = static_cast<pid_t>(p.processId());
        ::kill(pid, SIGINT);
        ::kill(pid, SIGINT);
        QVERIFY(p.waitForFinished(60'000));
        const QStringList left = entries(out);
        for (const QString& e : left) QVERIFY2(!e.startsWith('.'), qPrintable(e));
        if (p.exitStatus() == QProcess::CrashExit) {
            QVERIFY2(left.isEmpty(), qPrintable(left.join(' ')));
        } else {
            QCOMPARE(p.exitCode(), 130);
            QCOMPARE(left, written);
        }
    }

    void fullDiskLeavesTheOldFilesIntact() {
        TinyDisk disk(64);  // a 20 s run's CSV is about 9 MB
        if (!disk.valid()) QSKIP("mounting a tmpfs needs root");
        const QString out = disk.path() + "/out";
        QVERIFY(QDir().mkpath(out));
        writeFile(out + "/trajectory.csv", "earlier run\n");
        writeFile(out + "/metrics.json", "{\"earlier\": true}\n");
        const Outcome o = runToEnd({"run", ":paper-sine", "--out", out});
        QCOMPARE(o.status, QProcess::NormalExit);
        QCOMPARE(o.code, 1);
        QVERIFY2(o.err.contains(out + "/trajectory.csv: "), qPrintable(o.err));
        QVERIFY2(o.err.contains("No space left on device"), qPrintable(o.err));
        QCOMPARE(entries(out), QStringList({"metrics.json", "trajectory.csv"}));  // no leftovers
        QCOMPARE(readAll(out + "/trajectory.csv"), QByteArray("earlier run\n"));
        QCOMPARE(readAll(out + "/metrics.json"), QByteArray("{\"earlier\": true}\n"));

        // compare's table is small: fill the disk first so it cannot be written either.
        const Outcome c0 =
            runToEnd({"compare", ":paper-sine", "--controllers", "fsmc", "--out", out});
        QCOMPARE(c0.code, 0);
        const QByteArray table = readAll(out + "/comparison.csv");
        QFile filler(disk.path() + "/filler");
        QVERIFY(filler.open(QIODevice::WriteOnly));
        while (filler.write(QByteArray(4096, 'x')) == 4096 && filler.flush()) {
        }
        filler.close();
        const Outcome c =
            runToEnd({"compare", ":paper-sine", "--controllers", "smc", "--out", out});
        QCOMPARE(c.code, 1);
        QVERIFY2(c.err.contains("comparison.csv: "), qPrintable(c.err));
        QVERIFY2(c.err.contains("No space left on device"), qPrintable(c.err));
        QCOMPARE(readAll(out + "/comparison.csv"), table);  // still the fsmc table
    }

    void readOnlyFolderLeavesTheOldFilesIntact() {
        TinyDisk disk(1024);
        if (!disk.valid()) QSKIP("mounting a tmpfs needs root");  // root ignores chmod
        writeFile(disk.path() + "/trajectory.csv", "earlier run\n");
        QVERIFY(disk.makeReadOnly());
        const Outcome o = runToEnd({"run", ":paper-sine", "--out", disk.path()});
        QCOMPARE(o.code, 1);
        QVERIFY2(o.err.contains("Read-only file system"), qPrintable(o.err));
        QCOMPARE(o.err.count('\n'), 1);
        QCOMPARE(readAll(disk.path() + "/trajectory.csv"), QByteArray("earlier run\n"));
        const Outcome c =
            runToEnd({"compare", ":paper-sine", "--controllers", "smc", "--out", disk.path()});
        QCOMPARE(c.code, 1);
        QCOMPARE(entries(disk.path()), QStringList({"trajectory.csv"}));
    }

    // A run's files are one result: when the second cannot take its name (a folder is
    // in its place), the first is not replaced either.
    void resultFilesReplaceAllOrNone() {
        QTemporaryDir dir;
        const QString out = dir.filePath("out");
        QVERIFY(QDir().mkpath(out + "/metrics.json/inside"));
        writeFile(out + "/trajectory.csv", "earlier run\n");
        const Outcome o = runToEnd({"run", ":paper-sine", "--duration", "0.5", "--out", out});
        QCOMPARE(o.code, 1);
        QVERIFY2(o.err.contains(out + "/metrics.json: "), qPrintable(o.err));
        QCOMPARE(o.err.count('\n'), 1);
        QCOMPARE(readAll(out + "/trajectory.csv"), QByteArray("earlier run\n"));
        QCOMPARE(entries(out), QStringList({"metrics.json", "trajectory.csv"}));  // no leftovers

        // Where there was no CSV before, none is left behind.
        QVERIFY(QFile::remove(out + "/trajectory.csv"));
        QCOMPARE(runToEnd({"run", ":paper-sine", "--duration", "0.5", "--out", out}).code, 1);
        QCOMPARE(entries(out), QStringList({"metrics.json"}));

        // compare's .csv and .md likewise.
        const QString cmp = dir.filePath("cmp");
        QVERIFY(QDir().mkpath(cmp + "/comparison.md/inside"));
        writeFile(cmp + "/comparison.csv", "earlier table\n");
        const Outcome c = runToEnd(
            {"compare", ":paper-sine", "--controllers", "smc", "--duration", "0.5", "--out", cmp});
        QCOMPARE(c.code, 1);
        QVERIFY2(c.err.contains(cmp + "/comparison.md: "), qPrintable(c.err));
        QCOMPARE(readAll(cmp + "/comparison.csv"), QByteArray("earlier table\n"));
        QCOMPARE(entries(cmp), QStringList({"comparison.csv", "comparison.md"}));
    }

    void folderThatCannotBeMade() {
        QTemporaryDir dir;
        writeFile(dir.filePath("file"), "a file, not a folder\n");
        const QString out = dir.filePath("file/out");
        const Outcome o = runToEnd({"run", ":paper-sine", "--out", out});
        QCOMPARE(o.code, 1);
        QVERIFY2(o.err.contains(out + ": cannot create the directory"), qPrintable(o.err));
        const Outcome c =
            runToEnd({"compare", ":paper-sine", "--controllers", "smc", "--out", out});
        QCOMPARE(c.code, 1);
        QVERIFY2(c.err.contains(out + ": cannot create the directory"), qPrintable(c.err));
        const Outcome p =
            runToEnd({"run", ":paper-sine", "--out", dir.filePath("ok"), "--plots", out});
        QCOMPARE(p.code, 1);
        QVERIFY2(p.err.contains("--plots: "), qPrintable(p.err));
        QCOMPARE(readAll(dir.filePath("file")), QByteArray("a file, not a folder\n"));
    }
};

QTEST_GUILESS_MAIN(TestCliFaults)
#include "test_cli_faults.moc"
