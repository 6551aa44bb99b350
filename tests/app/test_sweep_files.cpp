// `slidingarm sweep --shard`, `--merge` and `--resume` as a user runs them: shards merged
// equal one process; a merge or a resume reads every row and refuses a damaged, doubled or
// foreign file, naming its line, and writes nothing then; merge and report take only their
// options.
#include <QDir>
#include <QJsonArray>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <functional>

#include <signal.h>

#include "CsvTable.h"
#include "RunProgram.h"

namespace {

const QStringList kGrid{"--vary", "uncertainty.percent=-10:10:3", "--vary",
                        "disturbance.amplitude=0.5:2:3"};

// A sweep of 6 runs (3 points x smc, sta): small enough to take apart line by line.
const QStringList kSmall{"sweep",
                         ":paper-sine",
                         "--controllers",
                         "smc,sta",
                         "--duration",
                         "0.2",
                         "--plant",
                         "analytic",
                         "--quiet",
                         "--vary",
                         "uncertainty.percent=-10:10:3"};

void writeBytes(const QString& path, const QByteArray& bytes) {
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    QCOMPARE(f.write(bytes), bytes.size());
}

// A copy of a sweep folder's two files, to be damaged.
void copySweep(const QString& from, const QString& to, const QString& stem = "sweep") {
    QVERIFY(QDir().mkpath(to));
    for (const char* ext : {".csv", ".json"})
        QVERIFY(QFile::copy(from + "/sweep" + ext, to + "/" + stem + ext));
}

// The lines of a file, each with its line break (the last one without, if it lacks it).
QList<QByteArray> linesOf(const QByteArray& bytes) {
    QList<QByteArray> lines;
    for (qsizetype at = 0; at < bytes.size();) {
        qsizetype end = bytes.indexOf('\n', at);
        end = end < 0 ? bytes.size() : end + 1;
        lines << bytes.mid(at, end - at);
        at = end;
    }
    return lines;
}

// A file's lines (index 0 the header) changed by `edit`, which may also drop or add some.
using LineEdit = std::function<void(QList<QByteArray>&)>;
void editLines(const QString& path, const LineEdit& edit) {
    QList<QByteArray> lines = linesOf(readAll(path));
    edit(lines);
    writeBytes(path, lines.join());
}

void setJson(const QString& path, const char* key, const QJsonValue& value) {
    QJsonObject o = readJson(path);
    o[key] = value;
    writeBytes(path, QJsonDocument(o).toJson());
}

}  // namespace

class TestSweepFiles : public QObject {
    Q_OBJECT
    QTemporaryDir small_;  // kSmall whole and as shards 1/2 (runs 0 to 2) and 2/2 (3 to 5)

    [[nodiscard]] QString small(const char* name) const { return small_.filePath(name); }

  private slots:
    void initTestCase() {
        QCOMPARE(slidingarm(kSmall + QStringList{"--out", small("whole")}).code, 0);
        for (const char* k : {"1", "2"})
            QCOMPARE(slidingarm(kSmall + QStringList{"--shard", QString(k) + "/2", "--out",
                                                     small_.filePath(QString("part") + k)})
                         .code,
                     0);
        QCOMPARE(readAll(small("whole/sweep.csv")).count('\n'), 1 + 6 * 2);
    }

    void shardsMergedEqualOneProcess() {
        QTemporaryDir dir;
        const QStringList common =
            QStringList{"sweep", ":paper-sine", "--controllers", "smc,tsmc,sta", "--duration",
                        "0.5",   "--plant",     "analytic",      "--quiet"} +
            kGrid;
        QCOMPARE(slidingarm(common + QStringList{"--out", dir.filePath("whole")}).code, 0);
        for (const char* k : {"1", "2", "3"})
            QCOMPARE(slidingarm(common + QStringList{"--shard", QString(k) + "/3", "--out",
                                                     dir.filePath(QString("part") + k)})
                         .code,
                     0);
        // Given out of order: the merge puts the rows in run order.
        const Result m =
            slidingarm({"sweep", "--merge", dir.filePath("part3"), dir.filePath("part1"),
                        dir.filePath("part2"), "--out", dir.filePath("merged")});
        QVERIFY2(m.code == 0, qPrintable(m.err));
        const QByteArray whole = readAll(dir.filePath("whole/sweep.csv"));
        QVERIFY(whole.count('\n') == 1 + 27 * 2);
        QCOMPARE(readAll(dir.filePath("merged/sweep.csv")), whole);
        QVERIFY(readAll(dir.filePath("part1/sweep.csv")) != whole);
        // The tally counts every shard's runs, as one process's does.
        const QJsonValue merged = readJson(dir.filePath("merged/sweep.json")).value("status");
        const QJsonValue one = readJson(dir.filePath("whole/sweep.json")).value("status");
        QVERIFY2(merged == one, QJsonDocument(merged.toObject()).toJson().constData());
        QCOMPARE(one["smc"]["finished"].toInt(), 9);
        // A missing shard is refused.
        const Result partial = slidingarm({"sweep", "--merge", dir.filePath("part1"),
                                           dir.filePath("part2"), "--out", dir.filePath("m2")});
        QCOMPARE(partial.code, 2);
        QVERIFY2(partial.err.contains("the shards hold"), qPrintable(partial.err));
    }

    // The same shard twice, by the same path or another, would hold its runs twice.
    void mergeRefusesAShardListedTwice() {
        const QString p1 = small("part1"), p2 = small("part2");
        QTemporaryDir dir;
        for (const QStringList& shards :
             {QStringList{p1, p1, p2}, QStringList{p1, p2, p1 + "/."}}) {
            const Result r = slidingarm(QStringList{"sweep", "--merge"} + shards +
                                        QStringList{"--out", dir.path()});
            QCOMPARE(r.code, 2);
            QVERIFY2(r.err.contains(" is listed twice"), qPrintable(r.err));
            QCOMPARE(r.err.count('\n'), 1);
            QVERIFY(!QFile::exists(dir.filePath("sweep.csv")));
        }
        // Shards of two splits hold some runs twice.
        const Result both =
            slidingarm({"sweep", "--merge", small("whole"), p2, "--out", dir.path()});
        QCOMPARE(both.code, 2);
        QVERIFY2(both.err.contains("run 3 is in both "), qPrintable(both.err));
        QVERIFY(!QFile::exists(dir.filePath("sweep.csv")));
    }

    // Every row of every shard is read and checked against its sweep.json before the merge
    // writes anything; so are the shards' versions and plans.
    void mergeRefusesDamagedShards() {
        struct Damage {
            const char* name;
            std::function<void(const QString& part2)> edit;
            QString named;
        };
        const auto lines = [](const LineEdit& edit) {
            return [edit](const QString& d) { editLines(d + "/sweep.csv", edit); };
        };
        // part2's lines: 1 the header, then runs 3, 4 and 5 (sta, smc, sta), two rows each.
        const std::vector<Damage> damages{
            {"a joint row missing", lines([](auto& l) { l.removeAt(4); }),
             "part2/sweep.csv: line 5: "},
            {"a value that is not a number", lines([](auto& l) {
                 QList<QByteArray> cells = l[3].split(',');
                 cells[7] = "abc";
                 l[3] = cells.join(',');
             }),
             "part2/sweep.csv: line 4: a rmsError that is not a number"},
            {"an extra column", lines([](auto& l) { l[5].insert(l[5].size() - 1, ",1"); }),
             "part2/sweep.csv: line 6: not as many cells as the header"},
            {"no final line break", lines([](auto& l) { l.back().chop(1); }),
             "part2/sweep.csv: line 7: "},
            {"the last run missing", lines([](auto& l) { l.remove(5, 2); }),
             "part2/sweep.csv: line 6: "},
            {"a run twice", lines([](auto& l) {
                 const QByteArray a = l[3], b = l[4];
                 l.insert(5, b);
                 l.insert(5, a);
             }),
             "part2/sweep.csv: line 6: "},
            {"another controller", lines([](auto& l) {
                 l[1].replace(",sta,", ",ctc,");
                 l[2].replace(",sta,", ",ctc,");
             }),
             "part2/sweep.csv: line 2: "},
            {"rows of another range",
             [](const QString& d) {
                 setJson(d + "/sweep.json", "firstRun", 2);
                 setJson(d + "/sweep.json", "runsDone", 4);
             },
             "part2/sweep.csv: line 2: "},
            {"another version",
             [](const QString& d) { setJson(d + "/sweep.json", "slidingarm", "0.0.0"); }, "0.0.0"},
            {"another plan",
             [](const QString& d) {
                 setJson(d + "/sweep.json", "controllers", QJsonArray{"smc", "ctc"});
             },
             "not a shard of the same sweep"},
        };
        for (const Damage& d : damages) {
            QTemporaryDir dir;
            copySweep(small("part2"), dir.filePath("part2"));
            d.edit(dir.filePath("part2"));
            const Result r = slidingarm({"sweep", "--merge", small("part1"), dir.filePath("part2"),
                                         "--out", dir.filePath("merged")});
            QVERIFY2(r.code == 2, d.name);
            QVERIFY2(r.err.contains(d.named), qPrintable(d.name + (": " + r.err)));
            QVERIFY2(r.err.count('\n') == 1, qPrintable(r.err));
            QVERIFY2(!QFileInfo::exists(dir.filePath("merged")), d.name);
        }
    }

    // The options --merge and --report have no use for are refused, not ignored.
    void mergeAndReportTakeOnlyTheirOptions() {
        QTemporaryDir dir;
        const QStringList merge{"sweep",        "--merge", small("part1"),
                                small("part2"), "--out",   dir.filePath("merged")};
        const QStringList report{"sweep", "--report", small("whole"), "--spec", "rms<=1"};
        const std::vector<std::pair<QStringList, QString>> cases{
            {merge + QStringList{"--vary", "arm.m1=1:2:2"}, "--vary"},
            {merge + QStringList{"--resume", small("whole")}, "--resume"},
            {merge + QStringList{"--jobs", "2"}, "--jobs"},
            {merge + QStringList{"--duration", "1", "--controllers", "smc"},
             "--duration, --controllers"},
            {merge + QStringList{"--keep-partial"}, "--keep-partial"},
            {report + QStringList{"--out", dir.filePath("elsewhere")}, "--out"},
            {report + QStringList{"--shard", "1/2"}, "--shard"},
            {report + QStringList{"--monte-carlo", "4"}, "--monte-carlo"},
        };
        for (const auto& [args, named] : cases) {
            const Result r = slidingarm(args);
            QVERIFY2(r.code == 2, qPrintable(args.join(' ')));
            QVERIFY2(r.err.contains("does not take " + named), qPrintable(r.err));
            QCOMPARE(r.err.count('\n'), 1);
            QVERIFY(!QFileInfo::exists(dir.filePath("merged")));
            QVERIFY(!QFileInfo::exists(small("whole/spec.csv")));
        }
    }

    void resumeEqualsUninterrupted() {
        QTemporaryDir dir;
        const QStringList plan{"sweep",
                               ":paper-sine",
                               "--plant",
                               "analytic",
                               "--duration",
                               "2",
                               "--quiet",
                               "--vary",
                               "uncertainty.percent=-40:40:41",
                               "--vary",
                               "disturbance.amplitude=0:10:11"};
        QCOMPARE(slidingarm(plan + QStringList{"--out", dir.filePath("whole")}).code, 0);
        QProcess p;
        p.start(QStringLiteral(SLIDINGARM_EXE),
                plan + QStringList{"--keep-partial", "--out", dir.filePath("cut")});
        QVERIFY(p.waitForReadyRead(60'000));  // the first line: the runs have started
        QTest::qWait(700);
        ::kill(static_cast<pid_t>(p.processId()), SIGINT);
        QVERIFY(p.waitForFinished(60'000));
        QCOMPARE(p.exitCode(), 130);
        const QByteArray kept = readAll(dir.filePath("cut/sweep.partial.csv"));
        QVERIFY(!kept.isEmpty());
        const qsizetype keptRows = kept.count('\n') - 1;
        const Result r = slidingarm(plan + QStringList{"--resume", dir.filePath("cut")});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY2(r.out.contains(QString("resuming after %1 runs done").arg(keptRows / 2)),
                 qPrintable(r.out));
        QCOMPARE(readAll(dir.filePath("cut/sweep.csv")), readAll(dir.filePath("whole/sweep.csv")));
        QVERIFY(!QFile::exists(dir.filePath("cut/sweep.partial.csv")));
        // The tallies count the carried runs too.
        const QJsonObject status = readJson(dir.filePath("cut/sweep.json"))["status"].toObject();
        QCOMPARE(status["smc"].toObject()["finished"].toInt(), 451);
        // Another plan is refused.
        QVERIFY(
            QFile::copy(dir.filePath("whole/sweep.csv"), dir.filePath("whole/sweep.partial.csv")));
        QVERIFY(QFile::copy(dir.filePath("whole/sweep.json"),
                            dir.filePath("whole/sweep.partial.json")));
        const Result other =
            slidingarm({"sweep", ":paper-sine", "--plant", "analytic", "--duration", "2", "--vary",
                        "arm.m1=1:2:3", "--resume", dir.filePath("whole")});
        QCOMPARE(other.code, 2);
        QVERIFY2(other.err.contains("had another plan"), qPrintable(other.err));
    }

    // The rows a partial file carries over are read and checked as merge checks a shard's:
    // a damaged one is refused, naming the line, and nothing is written.
    void resumeRefusesADamagedPartialFile() {
        struct Damage {
            const char* name;
            LineEdit edit;
            int runsDone = 4;
            QString named;  // empty: resumes
        };
        // The partial file's lines: 1 the header, then runs 0 to 3 (smc, sta, smc, sta) two
        // rows each, as an interruption after 4 runs keeps them.
        const std::vector<Damage> damages{
            {"intact", [](auto&) {}, 4, {}},
            {"a line twice", [](auto& l) { l.insert(4, l[3]); }, 4, "line 5: "},
            {"the last row cut short", [](auto& l) { l[8] = l[8].left(l[8].size() / 2); }, 4,
             "line 9: "},
            {"a row deleted", [](auto& l) { l.removeAt(3); }, 4, "line 4: "},
            {"a run twice",
             [](auto& l) {
                 const QByteArray a = l[3], b = l[4];
                 l.insert(5, b);
                 l.insert(5, a);
             },
             4, "line 6: "},
            {"another controller",
             [](auto& l) {
                 l[3].replace(",sta,", ",ctc,");
                 l[4].replace(",sta,", ",ctc,");
             },
             4, "line 4: "},
            {"a varied value changed",
             [](auto& l) {
                 l[3].replace("1,0,-10,", "1,0,-9,");
                 l[4].replace("1,0,-10,", "1,0,-9,");
             },
             4, "line 4: "},
            {"more runs than its json counts", [](auto&) {}, 3, "line 8: "},
            {"fewer runs than its json counts", [](auto&) {}, 5, "line 10: "},
        };
        const QByteArray whole = readAll(small("whole/sweep.csv"));
        for (const Damage& d : damages) {
            QTemporaryDir dir;
            const QString cut = dir.filePath("cut");
            copySweep(small("whole"), cut, "sweep.partial");
            editLines(cut + "/sweep.partial.csv", [&](QList<QByteArray>& l) {
                l.resize(1 + 4 * 2);
                d.edit(l);
            });
            setJson(cut + "/sweep.partial.json", "runsDone", d.runsDone);
            const Result r = slidingarm(kSmall + QStringList{"--resume", cut});
            if (d.named.isEmpty()) {
                QVERIFY2(r.code == 0, qPrintable(r.err));
                QVERIFY2(r.out.contains("resuming after 4 runs done"), qPrintable(r.out));
                QCOMPARE(readAll(cut + "/sweep.csv"), whole);
                continue;
            }
            QVERIFY2(r.code == 2, d.name);
            QVERIFY2(r.err.contains(cut + "/sweep.partial.csv: " + d.named),
                     qPrintable(d.name + (": " + r.err)));
            QVERIFY2(r.err.contains("damaged: remove sweep.partial.csv and sweep.partial.json"),
                     qPrintable(r.err));
            QCOMPARE(r.err.count('\n'), 1);
            QVERIFY2(!QFile::exists(cut + "/sweep.csv"), d.name);
            QVERIFY(QFile::exists(cut + "/sweep.partial.csv"));
        }
    }

    // The fraction meeting a spec, counted again here from sweep.csv, and its interval
    // at the two ends where Clopper-Pearson has a closed form: (α/2)^(1/n).
};

QTEST_GUILESS_MAIN(TestSweepFiles)
#include "test_sweep_files.moc"
