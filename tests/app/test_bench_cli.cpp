// `slidingarm bench` as a user runs it, functionally: the JSON it prints names every figure
// asked for with an ordered spread, the derived figures follow from them, the single-thread
// figures say which CPU they ran on, and bad options are refused. Speed is never asserted.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTest>

#include <cmath>
#include <thread>

namespace {

struct Result {
    int code = -1;
    QByteArray out;
    QString err;
};

Result bench(const QStringList& args) {
    QProcess p;
    p.start(QStringLiteral(SLIDINGARM_EXE), QStringList{QStringLiteral("bench")} + args);
    if (!p.waitForFinished(300'000)) return {};
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, p.readAllStandardOutput(),
            QString::fromUtf8(p.readAllStandardError())};
}

QJsonObject figure(const QJsonObject& doc, const QString& key) {
    for (const QJsonValue& v : doc.value(QStringLiteral("figures")).toArray())
        if (v.toObject().value(QStringLiteral("key")).toString() == key) return v.toObject();
    return {};
}

double derived(const QJsonObject& doc, const QString& key) {
    for (const QJsonValue& v : doc.value(QStringLiteral("derived")).toArray())
        if (v.toObject().value(QStringLiteral("key")).toString() == key)
            return v.toObject().value(QStringLiteral("value")).toDouble(NAN);
    return NAN;
}

}  // namespace

class TestBenchCli : public QObject {
    Q_OBJECT
  private slots:
    void quickJsonRun() {
        const Result r = bench({"--quick", "--json", "--only", "floor,step"});
        QCOMPARE(r.code, 0);
        QJsonParseError e{};
        const QJsonObject doc = QJsonDocument::fromJson(r.out, &e).object();
        QCOMPARE(e.error, QJsonParseError::NoError);
        QCOMPARE(doc.value(QStringLiteral("quick")).toBool(), true);
        const QJsonObject machine = doc.value(QStringLiteral("machine")).toObject();
        QCOMPARE(machine.value(QStringLiteral("cores")).toInt(),
                 int(std::thread::hardware_concurrency()));
        // Pinned to the CPU it started on (always one this process may use).
        const int cpu = machine.value(QStringLiteral("pinnedCpu")).toInt(-2);
        QVERIFY2(cpu >= 0, qPrintable(QString::number(cpu)));
        for (const char* key :
             {"floor.bullet", "floor.bullet.world", "step.bullet", "step.analytic",
              "step.bullet.norecord", "step.analytic.norecord"}) {
            const QJsonObject f = figure(doc, QString::fromLatin1(key));
            QVERIFY2(!f.isEmpty(), key);
            for (const char* clock : {"cpu", "wall"}) {
                const QJsonObject t = f.value(QString::fromLatin1(clock)).toObject();
                const double p10 = t.value(QStringLiteral("p10")).toDouble(),
                             med = t.value(QStringLiteral("median")).toDouble(),
                             p90 = t.value(QStringLiteral("p90")).toDouble();
                QVERIFY2(p10 > 0.0 && p10 <= med && med <= p90, key);
            }
        }
        // Groups not asked for are not measured.
        QVERIFY(figure(doc, QStringLiteral("compute.nftsmc-t2")).isEmpty());
        // The derived figures are the stated functions of the measured ones.
        const auto median = [&](const char* key) {
            return figure(doc, QString::fromLatin1(key))
                .value(QStringLiteral("cpu"))
                .toObject()
                .value(QStringLiteral("median"))
                .toDouble();
        };
        QVERIFY(std::abs(derived(doc, QStringLiteral("ratio.step_over_floor")) -
                         median("step.bullet") / median("floor.bullet")) < 1e-9);
        QVERIFY(std::abs(derived(doc, QStringLiteral("ratio.step_over_world")) -
                         median("step.bullet") / median("floor.bullet.world")) < 1e-9);
        QVERIFY(std::abs(derived(doc, QStringLiteral("rtf.analytic")) -
                         1e9 / (1000.0 * median("step.analytic"))) < 1e-6);
    }

    void pinsToTheCpuAskedFor() {
        // A CPU this process may run on: the one an unpinned run reports it started on.
        const Result first = bench({"--quick", "--json", "--only", "floor"});
        QCOMPARE(first.code, 0);
        const auto pinned = [](const Result& r) {
            return QJsonDocument::fromJson(r.out)
                .object()
                .value(QStringLiteral("machine"))
                .toObject()
                .value(QStringLiteral("pinnedCpu"))
                .toInt(-2);
        };
        const int cpu = pinned(first);
        QVERIFY(cpu >= 0);
        const Result r =
            bench({"--quick", "--json", "--only", "floor", "--cpu", QString::number(cpu)});
        QCOMPARE(r.code, 0);
        QCOMPARE(pinned(r), cpu);
    }

    void refusesBadOptions() {
        const Result notACpu = bench({"--quick", "--only", "floor", "--cpu", "100000"});
        QCOMPARE(notACpu.code, 2);
        QVERIFY2(notACpu.err.contains(QStringLiteral("--cpu = 100000")), qPrintable(notACpu.err));
        const Result word = bench({"--quick", "--only", "floor", "--cpu", "first"});
        QCOMPARE(word.code, 2);
        QVERIFY2(word.err.contains(QStringLiteral("--cpu")), qPrintable(word.err));
        const Result group = bench({"--quick", "--only", "floor,warp"});
        QCOMPARE(group.code, 2);
        QVERIFY2(group.err.contains(QStringLiteral("\"warp\"")), qPrintable(group.err));
        QVERIFY(group.out.isEmpty());
    }
};

QTEST_GUILESS_MAIN(TestBenchCli)
#include "test_bench_cli.moc"
