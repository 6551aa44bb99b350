// Bad scenario input the app/ tests do not already cover: every field just outside
// its range, huge and deep documents, control characters and huge keys, and the
// command line's non-finite numbers. Each is refused with one line naming the
// file, the field and the rule; nothing crashes or hangs.
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <limits>

#include "OutOfRange.h"
#include "io/ScenarioIo.h"
#include "params/Number.h"
#include "sim/Scenario.h"

using sa::io::ScenarioError;

namespace {

// The refusal of json, or a failed QVERIFY when it is accepted.
QString refusal(const QByteArray& json, QString* field = nullptr) {
    try {
        sa::io::parseScenario(json, QStringLiteral("bad.json"));
    } catch (const ScenarioError& e) {
        if (field) *field = QString::fromStdString(e.field());
        return QString::fromStdString(e.what());
    }
    return {};
}

}  // namespace

class TestBadInput : public QObject {
    Q_OBJECT
  private slots:
    void everyFieldOutsideItsRangeIsRefused() {
        const std::vector<OutOfRangeCase> cases = outOfRangeCases();
        qInfo("%zu cases", cases.size());
        QVERIFY(cases.size() > 60);  // every table took part
        for (const OutOfRangeCase& c : cases) {
            QString field;
            const QString what = refusal(c.json, &field);
            QVERIFY2(!what.isEmpty(), c.json.constData());
            QVERIFY2(what.startsWith("bad.json: " + c.field + " = "), qPrintable(what));
            QVERIFY2(what.contains(c.rule), qPrintable(what));
            QVERIFY2(!what.contains('\n'), qPrintable(what));
            QCOMPARE(field, c.field);
        }
    }

    void theIssuesExamples_data() {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QString>("message");
        QTest::newRow("beta at 1")
            << QByteArray(R"({"nftsmc": {"beta": 1}})") << "nftsmc.beta = 1: must lie in (1, 2)";
        QTest::newRow("beta at 2")
            << QByteArray(R"({"nftsmc": {"beta": 2}})") << "nftsmc.beta = 2: must lie in (1, 2)";
        QTest::newRow("alpha = beta")
            << QByteArray(R"({"nftsmc": {"alpha": 1.5, "beta": 1.5}})") << "nftsmc.alpha = 1.5";
        QTest::newRow("negative gain")
            << QByteArray(R"({"reaching": {"k01": -5}})") << "reaching.k01 = -5: must lie in";
        QTest::newRow("zero rate")
            << QByteArray(R"({"loop": {"rate": 0}})") << "loop.rate = 0: must lie in";
        QTest::newRow("negative rate")
            << QByteArray(R"({"loop": {"rate": -1000}})") << "loop.rate = -1000: must lie in";
        QTest::newRow("zero duration")
            << QByteArray(R"({"loop": {"duration": 0}})") << "loop.duration = 0: must lie in";
        QTest::newRow("duration beyond a day") << QByteArray(R"({"loop": {"duration": 1e6}})")
                                               << "loop.duration = 1000000: must lie in";
        QTest::newRow("rate beyond the cap")
            << QByteArray(R"({"loop": {"rate": 1e6}})") << "loop.rate = 1000000: must lie in";
    }
    void theIssuesExamples() {
        QFETCH(QByteArray, json);
        QFETCH(QString, message);
        const QString what = refusal(json);
        QVERIFY2(what.startsWith("bad.json: "), qPrintable(what));
        QVERIFY2(what.contains(message), qPrintable(what));
    }

    void hugeAndDeepDocumentsAreRefused_data() {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QString>("named");
        QByteArray longArray = R"({"arm": {"m1": [)";
        for (int i = 0; i < 100'000; ++i) longArray += "1,";
        longArray += "1]}}";
        QTest::newRow("array of 100,000 numbers") << longArray << "arm.m1 = an array";
        const QByteArray deep = QByteArray(100'000, '[') + QByteArray(100'000, ']');
        QTest::newRow("100,000 nested arrays") << deep << "nested deeper than 64 levels";
        const QByteArray deepObject =
            QByteArray(R"({"arm": )") + QByteArray(50'000, '[') + QByteArray(50'000, ']') + "}";
        QTest::newRow("nested arrays as a value") << deepObject << "bad.json: ";
        QTest::newRow("string of 900 KB for a number")
            << QByteArray(R"({"arm": {"m1": ")") + QByteArray(900'000, 'x') + "\"}}"
            << "arm.m1 = \"xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx\": must be a number";
        QTest::newRow("900 KB key")
            << QByteArray("{\"") + QByteArray(900'000, 'k') + "\": {}}"
            << "\"kkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkk\"...: unknown section";
        QTest::newRow("newline in a key")
            << QByteArray(R"({"arm": {"m1\nm2": 1}})") << R"(arm."m1\nm2": unknown field)";
        QTest::newRow("NUL in a key") << QByteArray(R"({"arm\u0000": {}})") << "unknown section";
        QTest::newRow("invalid UTF-8")
            << QByteArray("{\"arm\": {\"m1\xff\xfe\": 1}}") << "bad.json: ";
        QTest::newRow("empty") << QByteArray() << "not valid JSON";
        QTest::newRow("only whitespace") << QByteArray("  \n ") << "not valid JSON";
        QTest::newRow("-0 for a positive gain")
            << QByteArray(R"({"nftsmc": {"k1": -0}})") << "nftsmc.k1 = 0: must lie in (0, 100]";
        QTest::newRow("denormal rate") << QByteArray(R"({"loop": {"rate": 5e-324}})")
                                       << "loop.rate = 5e-324: must lie in [1, 100000]";
    }
    void hugeAndDeepDocumentsAreRefused() {
        QFETCH(QByteArray, json);
        QFETCH(QString, named);
        const QString what = refusal(json);
        QVERIFY2(what.startsWith("bad.json: "), qPrintable(what.left(300)));
        QVERIFY2(what.contains(named), qPrintable(what.left(300)));
        QVERIFY2(!what.contains('\n'), qPrintable(what.left(300)));
        QVERIFY2(what.size() < 1024, qPrintable(what.left(300)));
    }

    void fileNameWithANewlineStaysOneLine() {
        try {
            sa::io::parseScenario(R"({"nftsmc": {"beta": 3}})", QStringLiteral("a\nb.json"));
            QFAIL("accepted");
        } catch (const ScenarioError& e) {
            const QString what = QString::fromStdString(e.what());
            QVERIFY2(!what.contains('\n'), qPrintable(what));
            QVERIFY2(what.startsWith(R"(a\x0ab.json: nftsmc.beta = 3)"), qPrintable(what));
        }
    }

    // The command line's --duration goes through QString::toDouble, which reads
    // "inf" and "nan": the tables' rules still refuse them, exit code 2, one line.
    void nonFiniteOnTheCommandLine_data() {
        QTest::addColumn<QString>("value");
        QTest::addColumn<QString>("named");
        QTest::newRow("inf") << "inf"
                             << "loop.duration = inf: must be a finite number";
        QTest::newRow("nan") << "nan"
                             << "loop.duration = nan: must be a finite number";
        QTest::newRow("1e999") << "1e999"
                               << "--duration = 1e999: must be a number of seconds";
        QTest::newRow("beyond the step cap") << "86400"
                                             << "loop.duration";
    }
    void nonFiniteOnTheCommandLine() {
        QFETCH(QString, value);
        QFETCH(QString, named);
        QTemporaryDir dir;
        QFile f(dir.filePath("s.json"));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(R"({"loop": {"rate": 100000}})");
        f.close();
        QProcess p;
        p.start(QStringLiteral(SLIDINGARM_EXE),
                {"run", f.fileName(), "--duration", value, "--out", dir.path()});
        QVERIFY(p.waitForFinished(60'000));
        const QString err = QString::fromUtf8(p.readAllStandardError());
        QCOMPARE(p.exitStatus(), QProcess::NormalExit);
        QCOMPARE(p.exitCode(), 2);
        QVERIFY2(err.contains(named), qPrintable(err));
        QCOMPARE(err.count('\n'), 1);
    }
};

QTEST_GUILESS_MAIN(TestBadInput)
#include "test_bad_input.moc"
