// `slidingarm sweep` as a user runs it: a grid's points equal single `run`s of the
// same scenarios; Monte Carlo draws follow from the seed; diverged and refused points
// are results; specs and reports; bad plans exit 2 naming the option. Shards, merge and
// resume: test_sweep_files.cpp.
#include <QDir>
#include <QJsonArray>
#include <QTest>

#include <algorithm>
#include <cmath>

#include "CsvTable.h"
#include "RunProgram.h"

namespace {

// The base scenario with row i's varied values, as a file for `run`.
QString pointScenario(const QTemporaryDir& dir, QJsonObject s, const CsvTable& t, std::size_t i) {
    for (const QString& path : {QString("uncertainty.percent"), QString("disturbance.amplitude")}) {
        const QStringList parts = path.split('.');
        QJsonObject section = s[parts[0]].toObject();
        section[parts[1]] = t.cell(i, path).toDouble();
        s[parts[0]] = section;
    }
    return writeScenario(dir, "point.json", QJsonDocument(s).toJson());
}

const QStringList kGrid{"--vary", "uncertainty.percent=-10:10:3", "--vary",
                        "disturbance.amplitude=0.5:2:3"};

}  // namespace

class TestSweep : public QObject {
    Q_OBJECT
  private slots:
    void gridPointsEqualSingleRuns() {
        QTemporaryDir dir;
        const Result r = slidingarm(
            QStringList{"sweep", ":paper-sine", "--controllers", "smc,nftsmc-t2", "--duration", "1",
                        "--plant", "analytic", "--quiet", "--out", dir.filePath("sweep")} +
            kGrid);
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY2(r.out.contains("9 points x 2 controllers = 18 runs"), qPrintable(r.out));
        const CsvTable t = readCsvTable(dir.filePath("sweep/sweep.csv"));
        // The scenario as swept (the preset with --duration and --plant applied).
        const QJsonObject base = readJson(dir.filePath("sweep/sweep.json"))["scenario"].toObject();
        QCOMPARE(base["loop"].toObject()["duration"].toDouble(), 1.0);
        QCOMPARE(t.rows.size(), std::size_t(36));
        QCOMPARE(t.cell(0, "uncertainty.percent"), "-10");
        QCOMPARE(t.cell(35, "disturbance.amplitude"), "2");
        for (std::size_t i = 0; i < t.rows.size(); i += 2) {
            const QString one = dir.filePath(QString("one%1").arg(i));
            const Result single = slidingarm({"run", pointScenario(dir, base, t, i), "--controller",
                                              t.cell(i, "controller"), "--out", one});
            QVERIFY2(single.code == 0, qPrintable(single.err));
            const QJsonArray joints = readJson(one + "/metrics.json")["joints"].toArray();
            for (int j = 0; j < 2; ++j) {
                const QJsonObject m = joints[j].toObject();
                for (const char* key : {"rmsError", "torqueEnergy", "chattering", "maxTorque"}) {
                    const double a = t.cell(i + j, key).toDouble(), b = m[key].toDouble();
                    QVERIFY2(std::abs(a - b) <= 1e-12 * std::max(1.0, std::abs(b)),
                             qPrintable(
                                 QString("row %1 %2: %3 vs %4").arg(i + j).arg(key).arg(a).arg(b)));
                }
                QCOMPARE(t.cell(i + j, "status"), "finished");
            }
        }
    }

    void monteCarloFollowsTheSeed() {
        QTemporaryDir dir;
        auto draw = [&](const QString& seed, const QString& out) {
            return slidingarm({"sweep", ":paper-sine", "--controllers", "smc", "--duration", "0.2",
                               "--plant", "analytic", "--quiet", "--monte-carlo", "40", "--seed",
                               seed, "--spread", "uncertainty.percent=±20", "--spread",
                               "disturbance.amplitude=±0.5", "--out", dir.filePath(out)});
        };
        QCOMPARE(draw("7", "a").code, 0);
        QCOMPARE(draw("7", "b").code, 0);
        QCOMPARE(draw("8", "c").code, 0);
        const QByteArray a = readAll(dir.filePath("a/sweep.csv"));
        QCOMPARE(readAll(dir.filePath("b/sweep.csv")), a);
        QVERIFY(readAll(dir.filePath("c/sweep.csv")) != a);
        const CsvTable t = readCsvTable(dir.filePath("a/sweep.csv"));
        QCOMPARE(t.rows.size(), std::size_t(80));
        // Uniform within the spreads around :paper-sine's 10 % and 1 N·m: all inside,
        // spread over both halves.
        int above = 0;
        for (std::size_t i = 0; i < t.rows.size(); i += 2) {
            const double u = t.cell(i, "uncertainty.percent").toDouble();
            const double d = t.cell(i, "disturbance.amplitude").toDouble();
            QVERIFY(u >= -10 && u <= 30);
            QVERIFY(d >= 0.5 && d <= 1.5);
            above += u > 10;
        }
        QVERIFY(above > 5 && above < 35);
        const QJsonObject meta = readJson(dir.filePath("a/sweep.json"));
        QCOMPARE(meta["monteCarlo"].toObject()["seed"].toString(), "7");
    }

    // A point that diverges or breaks a cross-field rule is a row, not an abort.
    void divergedAndRefusedPointsAreResults() {
        QTemporaryDir dir;
        const QString file = writeScenario(
            dir, "s.json",
            R"({"ctc": {"kp": 400, "kd": 40}, "loop": {"duration": 20, "divergeLimit": 100}})");
        // At 1 kHz the loop holds; sampled at 5 Hz the same gains are unstable.
        const Result r =
            slidingarm({"sweep", file, "--controllers", "ctc", "--plant", "analytic", "--quiet",
                        "--vary", "loop.rate=1000:5:2", "--out", dir.filePath("d")});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const CsvTable t = readCsvTable(dir.filePath("d/sweep.csv"));
        QCOMPARE(t.cell(0, "status"), "finished");
        QCOMPARE(t.cell(2, "status"), "diverged");
        QVERIFY(t.cell(2, "time").toDouble() < 20);
        // (the message is quoted: it holds commas; the split here cuts it at the first)
        QVERIFY(t.cell(2, "message").startsWith("\"diverged at t = "));

        const Result a =
            slidingarm({"sweep", ":paper-sine", "--controllers", "nftsmc", "--duration", "0.1",
                        "--quiet", "--vary", "nftsmc.alpha=1.2:2:2", "--out", dir.filePath("a")});
        QVERIFY2(a.code == 0, qPrintable(a.err));
        const CsvTable ta = readCsvTable(dir.filePath("a/sweep.csv"));
        QCOMPARE(ta.cell(0, "status"), "refused");
        QVERIFY2(ta.cell(0, "message").contains("nftsmc.alpha"), qPrintable(ta.cell(0, "message")));
        QCOMPARE(ta.cell(2, "status"), "finished");
    }

    // Interrupted with --keep-partial, then --resume: the same sweep.csv as one
    // uninterrupted run, without redoing the runs kept.
    void specCountsRunsMeetingIt() {
        QTemporaryDir dir;
        const QStringList plan{"sweep",
                               ":paper-sine",
                               "--controllers",
                               "smc,ctc",
                               "--duration",
                               "0.3",
                               "--plant",
                               "analytic",
                               "--quiet",
                               "--monte-carlo",
                               "40",
                               "--seed",
                               "3",
                               "--spread",
                               "uncertainty.percent=±20"};
        QCOMPARE(slidingarm(plan + QStringList{"--out", dir.filePath("all"), "--spec",
                                               "rms<=1e9,maxTorque>=0"})
                     .code,
                 0);
        const CsvTable all = readCsvTable(dir.filePath("all/spec.csv"));
        QCOMPARE(all.rows.size(), std::size_t(2));
        const double lower = std::pow(0.025, 1.0 / 40);  // 0.91189...
        for (std::size_t i = 0; i < 2; ++i) {
            QCOMPARE(all.cell(i, "runs"), QString("40"));
            QCOMPARE(all.cell(i, "met"), QString("40"));
            QVERIFY(std::abs(all.cell(i, "lower95").toDouble() - lower) < 1e-12);
            QCOMPARE(all.cell(i, "upper95").toDouble(), 1.0);
        }
        // A bound between the runs' own figures: the count equals a count made here.
        const CsvTable runs = readCsvTable(dir.filePath("all/sweep.csv"));
        std::vector<double> rms;
        for (std::size_t i = 0; i < runs.rows.size(); ++i)
            if (runs.cell(i, "controller") == "smc")
                rms.push_back(runs.cell(i, "rmsError").toDouble());
        std::vector<double> sorted = rms;
        std::sort(sorted.begin(), sorted.end());
        const double bound = sorted[sorted.size() / 2];
        int met = 0;
        for (std::size_t r = 0; r + 1 < rms.size(); r += 2)
            met += rms[r] <= bound && rms[r + 1] <= bound;
        QVERIFY(met > 0 && met < 40);
        const Result r = slidingarm({"sweep", "--report", dir.filePath("all"), "--spec",
                                     "rms<=" + QString::number(bound, 'g', 17)});
        QCOMPARE(r.code, 0);
        QVERIFY2(r.out.contains("| smc | 40 | " + QString::number(met) + " |"), qPrintable(r.out));
        const CsvTable some = readCsvTable(dir.filePath("all/spec.csv"));
        QCOMPARE(some.cell(0, "controller"), QString("smc"));
        QCOMPARE(some.cell(0, "met"), QString::number(met));
        // None met: the upper end is 1 - (α/2)^(1/n).
        QCOMPARE(slidingarm({"sweep", "--report", dir.filePath("all"), "--spec", "rms<=0"}).code,
                 0);
        const CsvTable none = readCsvTable(dir.filePath("all/spec.csv"));
        QCOMPARE(none.cell(0, "met"), QString("0"));
        QCOMPARE(none.cell(0, "lower95").toDouble(), 0.0);
        QVERIFY(std::abs(none.cell(0, "upper95").toDouble() - (1 - lower)) < 1e-12);
    }
    // --report reads sweep.csv back and names the line it cannot read.
    void reportRefusesAMalformedSweep() {
        QTemporaryDir dir;
        QCOMPARE(slidingarm({"sweep", ":paper-sine", "--controllers", "smc", "--duration", "0.1",
                             "--plant", "analytic", "--quiet", "--vary",
                             "uncertainty.percent=0:10:2", "--out", dir.path()})
                     .code,
                 0);
        QByteArray csv = readAll(dir.filePath("sweep.csv"));
        QVERIFY(csv.contains(",smc,2,finished,"));
        csv.replace(",smc,2,finished,", ",smc,3,finished,");  // the second row: line 3
        QFile f(dir.filePath("sweep.csv"));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(csv);
        f.close();
        const Result r = slidingarm({"sweep", "--report", dir.path(), "--spec", "rms<=1"});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("sweep.csv: line 3: a joint that is not 1 or 2"),
                 qPrintable(r.err));
        QVERIFY(!QFile::exists(dir.filePath("spec.csv")));
        const Result none = slidingarm({"sweep", "--report", dir.path()});
        QCOMPARE(none.code, 2);
        QVERIFY2(none.err.contains("takes --spec and/or --plots"), qPrintable(none.err));
    }
    // --plots draws what the grid allows, as PNG and SVG.
    void plotsFollowTheGrid() {
        QTemporaryDir dir;
        const QStringList base{"sweep", ":paper-sine", "--controllers", "smc,nftsmc", "--duration",
                               "0.2",   "--plant",     "analytic",      "--quiet"};
        QCOMPARE(slidingarm(
                     base + kGrid +
                     QStringList{"--out", dir.filePath("map"), "--plots", dir.filePath("map/fig")})
                     .code,
                 0);
        for (const char* m : {"rmsError", "chattering", "maxTorque"})
            for (const char* ext : {".png", ".svg"})
                QVERIFY2(QFile::exists(dir.filePath(QString("map/fig/heatmap-") + m + ext)), m);
        QVERIFY(!QFile::exists(dir.filePath("map/fig/curve-rmsError.png")));
        QCOMPARE(slidingarm(base + QStringList{"--vary", "uncertainty.percent=-10:10:5", "--out",
                                               dir.filePath("line"), "--plots",
                                               dir.filePath("line/fig")})
                     .code,
                 0);
        QVERIFY(QFile::exists(dir.filePath("line/fig/curve-rmsError.png")));
        QVERIFY(!QFile::exists(dir.filePath("line/fig/heatmap-rmsError.png")));
    }

    void badPlansExitWith2_data() {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("named");
        QTest::newRow("unknown field") << QStringList{"--vary", "foo.bar=1:2:3"}
                                       << "--vary = foo.bar=1:2:3: unknown field foo.bar";
        QTest::newRow("not numeric")
            << QStringList{"--vary", "plant.kind=1:2:3"} << "plant.kind is not a number";
        QTest::newRow("outside the range")
            << QStringList{"--vary", "uncertainty.percent=-60:10:3"}
            << "uncertainty.percent = -60 lies outside the field's range [-50, 100]";
        QTest::newRow("N < 1") << QStringList{"--vary", "uncertainty.percent=0:10:0"}
                               << "N must be a whole number of at least 1";
        QTest::newRow("malformed")
            << QStringList{"--vary", "uncertainty.percent=0:10"} << "must be FIELD=FROM:TO:N";
        QTest::newRow("over 10^6 points")
            << QStringList{"--vary", "arm.m1=1:2:1001", "--vary", "arm.m2=1:2:1000"}
            << "the grid has 1001000 points, more than 10^6; give --force";
        QTest::newRow("no plan") << QStringList{} << "give either --vary";
        QTest::newRow("spread too wide")
            << QStringList{"--monte-carlo", "5", "--spread", "uncertainty.percent=±70"}
            << "reaches -60, outside the field's range";
        // A field named twice: which value counts would be a guess.
        QTest::newRow("varied twice")
            << QStringList{"--vary", "uncertainty.percent=-20:20:3", "--vary",
                           "uncertainty.percent=0:10:2"}
            << "--vary = uncertainty.percent=0:10:2: uncertainty.percent is varied twice";
        QTest::newRow("spread twice") << QStringList{"--monte-carlo", "5",        "--spread",
                                                     "arm.m1=±0.1",   "--spread", "arm.m1=±0.2"}
                                      << "--spread = arm.m1=±0.2: arm.m1 is spread twice";
        // A whole-number field takes no fraction on any path, as in a file.
        QTest::newRow("grid of fractions of a whole number")
            << QStringList{"--vary", "plant.substeps=1:2:3"}
            << "plant.substeps is a whole number: 3 values from 1 to 2 would hold fractions";
        QTest::newRow("grid of a whole number, uneven steps")
            << QStringList{"--vary", "plant.substeps=1:4:3"}
            << "plant.substeps = 2.5: must be a whole number";
        QTest::newRow("spread of a whole number")
            << QStringList{"--monte-carlo", "5", "--spread", "plant.substeps=±1"}
            << "plant.substeps is a whole number and a uniform draw gives fractions";
        // The spread needs its ±: "+10" is not ±10.
        QTest::newRow("spread with a plus sign")
            << QStringList{"--monte-carlo", "5", "--spread", "uncertainty.percent=+10"}
            << "--spread = uncertainty.percent=+10: must be FIELD=±X (or FIELD=+-X)";
        QTest::newRow("spread without a sign")
            << QStringList{"--monte-carlo", "5", "--spread", "uncertainty.percent=10"}
            << "must be FIELD=±X";
        QTest::newRow("spread with a signed width")
            << QStringList{"--monte-carlo", "5", "--spread", "uncertainty.percent=±+10"}
            << "X must be a number >= 0";
        QTest::newRow("bad shard") << QStringList{"--vary", "arm.m1=1:2:2", "--shard", "3/2"}
                                   << "--shard = 3/2: must be K/N";
        QTest::newRow("unknown spec metric")
            << QStringList{"--vary", "arm.m1=1:2:2", "--spec", "rsm<=0.1"}
            << "--spec = rsm<=0.1: bound 'rsm<=0.1': unknown metric 'rsm'";
        QTest::newRow("spec without operator")
            << QStringList{"--vary", "arm.m1=1:2:2", "--spec", "rms=0.1"} << "has no <= or >=";
        QTest::newRow("duration twice")
            << QStringList{"--vary", "loop.duration=1:2:2", "--duration", "3"}
            << "--vary = loop.duration=1:2:2 and --duration = 3 both set loop.duration";
        QTest::newRow("duration twice, Monte Carlo")
            << QStringList{"--monte-carlo", "2", "--spread", "loop.duration=±1", "--duration", "3"}
            << "--spread = loop.duration=±1 and --duration = 3 both set loop.duration";
        QTest::newRow("unknown controller")
            << QStringList{"--vary", "arm.m1=1:2:2", "--controllers", "pid"}
            << "unknown controller pid";
    }
    void badPlansExitWith2() {
        QFETCH(QStringList, args);
        QFETCH(QString, named);
        QTemporaryDir dir;
        const Result r =
            slidingarm(QStringList{"sweep", ":paper-sine", "--out", dir.path()} + args);
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains(named), qPrintable(r.err));
        QCOMPARE(r.err.count('\n'), 1);
        QVERIFY(!QFile::exists(dir.filePath("sweep.csv")));
    }
};

QTEST_GUILESS_MAIN(TestSweep)
#include "test_sweep.moc"
