// The scenario reader and writer: defaults, round trips, and every way a file is refused.
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

#include "ScenarioCompare.h"
#include "io/ScenarioIo.h"

using sa::io::ScenarioError;

namespace {

sa::Scenario parse(const char* json) {
    return sa::io::parseScenario(json, "t.json").scenario;
}

// Sets field f of the section named `section` in s to v; false if no such field.
bool setField(sa::Scenario& s, std::string_view section, std::string_view field, double v) {
    bool done = false;
    sa::forEachSection(s, [&](std::string_view name, auto& sec) {
        using T = std::remove_cvref_t<decltype(sec)>;
        if (name != section) return;
        if (const auto* f = sa::findField<T>(field)) {
            f->set(sec, v);
            done = true;
        }
    });
    return done;
}

}  // namespace

class TestScenarioIo : public QObject {
    Q_OBJECT
  private slots:
    void emptyObjectIsTheDefaultScenario() {
        const auto f = sa::io::parseScenario("{}", "empty.json");
        QCOMPARE(QString::fromStdString(sa::test::firstDifference(f.scenario, sa::Scenario{})),
                 QString());
        QVERIFY(f.description.isEmpty());
        // The version may be stated; whitespace does not matter.
        parse(" { \"schema\" : 1 } ");
    }

    void writerWritesEveryFieldInTableOrder() {
        const QByteArray json = sa::io::scenarioToJson(sa::Scenario{}, "d");
        QVERIFY(json.startsWith("{\n  \"schema\": 1,\n  \"description\": \"d\",\n  \"arm\": {"));
        int fields = 0;
        sa::Scenario s;
        sa::forEachSection(s, [&](std::string_view name, auto& sec) {
            using T = std::remove_cvref_t<decltype(sec)>;
            QVERIFY2(json.contains('"' + QByteArray(name.data(), name.size()) + "\": {"),
                     name.data());
            for (const auto& f : T::fields()) {
                QVERIFY(json.contains('"' + QByteArray(f.info.name.data(), f.info.name.size()) +
                                      "\": "));
                ++fields;
            }
        });
        QVERIFY(fields > 30);
    }

    void roundTripOfEveryFieldAlone() {
        // Each field in turn set to an admissible, non-default, not-short decimal value:
        // written and read back, the scenario is the same, bit for bit.
        int covered = 0, total = 0;
        sa::Scenario defaults;
        sa::forEachSection(defaults, [&](std::string_view section, auto& sec) {
            using T = std::remove_cvref_t<decltype(sec)>;
            for (const auto& f : T::fields()) {
                ++total;
                const sa::Range r = f.info.range;
                const double lo = std::isfinite(r.min) ? r.min : -10.0;
                const double hi = std::isfinite(r.max) ? r.max : lo + 10.0;
                double v = lo + 0.3719 * (hi - lo);
                if (f.info.integer)
                    v = std::round(v) == f.get(sec) ? std::round(v) + 1 : std::round(v);
                if (v == f.get(sec)) v = lo + 0.6183 * (hi - lo);
                sa::Scenario s;
                setField(s, section, f.info.name, v);
                try {
                    sa::validate(s);
                } catch (const sa::ValidationError&) {
                    continue;  // a cross-field rule refuses this value alone
                }
                const QByteArray json = sa::io::scenarioToJson(s);
                const sa::Scenario back = sa::io::parseScenario(json, "rt.json").scenario;
                QCOMPARE(QString::fromStdString(sa::test::firstDifference(back, s)), QString());
                QCOMPARE(sa::io::scenarioToJson(back), json);
                ++covered;
            }
        });
        QVERIFY2(covered >= total * 3 / 4,
                 qPrintable(QStringLiteral("%1 of %2 fields").arg(covered).arg(total)));
    }

    void roundTripOfPresets() {
        const auto presets = sa::io::presets();
        QCOMPARE(presets.size(), std::size_t(4));
        for (const auto& p : presets) {
            QVERIFY2(!p.description.isEmpty() && !p.description.startsWith("(broken"),
                     qPrintable(p.description));
            const auto f = sa::io::loadScenario(':' + p.name);
            const QByteArray json = sa::io::scenarioToJson(f.scenario, f.description);
            const auto back = sa::io::parseScenario(json, "rt.json");
            QCOMPARE(QString::fromStdString(sa::test::firstDifference(back.scenario, f.scenario)),
                     QString());
            QCOMPARE(back.description, f.description);
        }
    }

    void presetsSayWhatTheIssueAsks() {
        const sa::Scenario t = sa::io::loadScenario(":paper-table1").scenario;
        QCOMPARE(t.initial.q1, 0.2);
        QCOMPARE(t.initial.q2, 0.8);
        QCOMPARE(t.initial.dq1, 0.0);
        QCOMPARE(t.initial.dq2, 0.0);
        QCOMPARE(t.loop.duration, 20.0);
        QCOMPARE(t.loop.rate, 1000.0);
        QCOMPARE(t.uncertainty.percent, 10.0);
        QCOMPARE(t.disturbance.amplitude, 1.0);
        QCOMPARE(t.disturbance.frequency, 1.0);
        QVERIFY(t.plant.kind == sa::PlantKind::Bullet);
        const sa::Scenario sine = sa::io::loadScenario(":paper-sine").scenario;
        QVERIFY(sine.reference.kind == sa::ReferenceKind::PaperSine);
        QCOMPARE(sine.reference.amplitude1, 1.0);
        QCOMPARE(sine.reference.frequency, 1.0);
        QVERIFY(sa::io::loadScenario(":paper-square").scenario.reference.kind ==
                sa::ReferenceKind::Square);
    }

    void saveIsReadBack() {
        QTemporaryDir dir;
        sa::Scenario s;
        s.control.nftsmc.k1 = 1.2345678901234567;
        const QString path = dir.filePath("sub/x.json");
        QString error;
        QVERIFY2(sa::io::saveScenario(path, s, "saved", &error), qPrintable(error));
        const auto f = sa::io::loadScenario(path);
        QCOMPARE(f.scenario.control.nftsmc.k1, 1.2345678901234567);
        QCOMPARE(f.description, QString("saved"));
    }

    void refused_data() {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QString>("field");
        QTest::addColumn<QString>("why");
        QTest::newRow("out of range") << QByteArray(R"({"nftsmc": {"beta": 2.3}})") << "nftsmc.beta"
                                      << "nftsmc.beta = 2.3: must lie in (1, 2)";
        QTest::newRow("cross-field")
            << QByteArray(R"({"nftsmc": {"alpha": 1.2}})") << "nftsmc.alpha"
            << "must be greater than beta";
        QTest::newRow("step cap") << QByteArray(R"({"loop": {"duration": 86400, "rate": 100000}})")
                                  << "loop.duration"
                                  << "steps";
        QTest::newRow("unknown field") << QByteArray(R"({"nftsmc": {"gama": 1}})") << "nftsmc.gama"
                                       << "unknown field; nftsmc has k1, k2";
        QTest::newRow("unknown section") << QByteArray(R"({"nftmsc": {}})") << "nftmsc"
                                         << "unknown section";
        QTest::newRow("string for number")
            << QByteArray(R"({"nftsmc": {"beta": "1.5"}})") << "nftsmc.beta"
            << "must be a number";
        QTest::newRow("bool for number") << QByteArray(R"({"arm": {"m1": true}})") << "arm.m1"
                                         << "must be a number";
        QTest::newRow("null for number") << QByteArray(R"({"arm": {"m1": null}})") << "arm.m1"
                                         << "must be a number";
        QTest::newRow("array for number") << QByteArray(R"({"arm": {"m1": [1]}})") << "arm.m1"
                                          << "must be a number";
        QTest::newRow("number for flag")
            << QByteArray(R"({"uncertainty": {"scaleLengths": 1}})") << "uncertainty.scaleLengths"
            << "true or false";
        QTest::newRow("unknown option")
            << QByteArray(R"({"controller": {"kind": "pid"}})") << "controller.kind"
            << "unknown option; one of nftsmc-t2";
        QTest::newRow("number for choice")
            << QByteArray(R"({"controller": {"kind": 1}})") << "controller.kind"
            << "must be one of";
        QTest::newRow("not whole")
            << QByteArray(R"({"plant": {"substeps": 1.5}})") << "plant.substeps"
            << "whole number";
        QTest::newRow("int overflow")
            << QByteArray(R"({"plant": {"substeps": 1e300}})") << "plant.substeps"
            << "must lie in";
        QTest::newRow("overflowing number") << QByteArray(R"({"arm": {"m1": 1e999}})") << ""
                                            << "";
        // The fuzzer's finding: a 2 KB literal that underflows was echoed whole.
        QTest::newRow("huge number literal")
            << ("{\"arm\": {\"m1\": -1.0e-" + QByteArray(1500, '9') + "}}") << ""
            << "the number -1.0e-99999999999999999999999999… (1506 characters) is not";
        // The second finding: a duplicate 600-character key was echoed whole.
        QTest::newRow("duplicate huge key") << ("{\"loop\": {\"" + QByteArray(600, 'w') +
                                                "\": 1, \"" + QByteArray(600, 'w') + "\": 2}}")
                                            << ""
                                            << "...: duplicate key at line 1";
        QTest::newRow("schema 2") << QByteArray(R"({"schema": 2})") << "schema"
                                  << "reads schema 1";
        QTest::newRow("schema string") << QByteArray(R"({"schema": "1"})") << "schema"
                                       << "reads schema 1";
        QTest::newRow("section not object") << QByteArray(R"({"arm": 1})") << "arm"
                                            << "must be an object";
        QTest::newRow("description number") << QByteArray(R"({"description": 3})") << "description"
                                            << "must be a string";
        QTest::newRow("top-level array") << QByteArray("[]") << ""
                                         << "must be a JSON object";
        QTest::newRow("malformed") << QByteArray("{\n  \"arm\": {\n") << ""
                                   << "not valid JSON at line 3";
        QTest::newRow("NaN literal") << QByteArray(R"({"arm": {"m1": NaN}})") << ""
                                     << "not valid JSON";
        QTest::newRow("trailing comma") << QByteArray(R"({"arm": {"m1": 1,}})") << ""
                                        << "not valid JSON";
        // Strict RFC 8259: Qt's own reader accepts every one of these.
        QTest::newRow("duplicate section")
            << QByteArray("{\"loop\": {\"duration\": 1},\n \"loop\": {\"rate\": 500}}") << ""
            << "loop: duplicate key at line 2, column 2 (first at line 1, column 2)";
        QTest::newRow("duplicate field")
            << QByteArray(R"({"loop": {"duration": "x", "duration": 1}})") << ""
            << "loop.duration: duplicate key at line 1";
        QTest::newRow("duplicate schema") << QByteArray(R"({"schema": 2, "schema": 1})") << ""
                                          << "schema: duplicate key";
        QTest::newRow("raw TAB in string") << QByteArray("{\"description\": \"a\tb\"}") << ""
                                           << "a raw control character (U+0009)";
        QTest::newRow("raw LF in string") << QByteArray("{\"description\": \"a\nb\"}") << ""
                                          << "not valid JSON at line 1";
        QTest::newRow("raw NUL") << QByteArray("{\"description\": \"a\0b\"}", 22) << ""
                                 << "a NUL byte";
        QTest::newRow("NUL after the object") << QByteArray("{}\0{", 4) << ""
                                              << "a NUL byte";
        QTest::newRow("number 1.") << QByteArray(R"({"loop": {"duration": 1.}})") << ""
                                   << "not valid JSON";
        QTest::newRow("number .5") << QByteArray(R"({"loop": {"duration": .5}})") << ""
                                   << "not valid JSON";
        QTest::newRow("invalid UTF-8") << QByteArray("{\"description\": \"\xff\"}") << ""
                                       << "not valid JSON";
        QTest::newRow("two roots") << QByteArray("{} {}") << ""
                                   << "not valid JSON";
        QTest::newRow("deep nesting")
            << QByteArray("{\"a\":") + QByteArray(100, '[') + QByteArray(100, ']') + "}"
            << ""
            << "nested deeper than 64 levels";
        QTest::newRow("description with newline")
            << QByteArray(R"({"description": "two\nlines"})") << "description"
            << "must be one line";
    }
    void refused() {
        QFETCH(QByteArray, json);
        QFETCH(QString, field);
        QFETCH(QString, why);
        try {
            sa::io::parseScenario(json, "bad.json");
            QFAIL("accepted");
        } catch (const ScenarioError& e) {
            const QString what = QString::fromStdString(e.what());
            QVERIFY2(what.startsWith("bad.json: "), qPrintable(what));
            QVERIFY2(!what.contains('\n'), qPrintable(what));
            QCOMPARE(e.file(), QString("bad.json"));
            if (QByteArray(QTest::currentDataTag()) == "overflowing number") {
                QVERIFY2(what.contains("not valid JSON"), qPrintable(what));
                return;
            }
            QCOMPARE(QString::fromStdString(e.field()), field);
            if (!field.isEmpty()) QVERIFY2(what.contains(field), qPrintable(what));
            QVERIFY2(what.contains(why), qPrintable(what));
            QVERIFY2(what.size() < 512, qPrintable(what));  // one readable line
        }
    }

    void fileSizeIsCapped() {
        QTemporaryDir dir;
        const QString path = dir.filePath("big.json");
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("{");
        f.write(QByteArray(sa::io::kMaxScenarioBytes, ' '));
        f.write("}");
        f.close();
        try {
            sa::io::loadScenario(path);
            QFAIL("accepted a file over the cap");
        } catch (const ScenarioError& e) {
            QVERIFY2(QString(e.what()).contains("larger than 1048576 bytes"), e.what());
        }
        // Just under the cap is read.
        QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write("{");
        f.write(QByteArray(sa::io::kMaxScenarioBytes - 2, ' '));
        f.write("}");
        f.close();
        sa::io::loadScenario(path);
    }

    void missingFileAndUnknownPreset() {
        try {
            sa::io::loadScenario("/nonexistent/x.json");
            QFAIL("accepted");
        } catch (const ScenarioError& e) {
            QVERIFY2(QString(e.what()).startsWith("/nonexistent/x.json: "), e.what());
        }
        try {
            sa::io::loadScenario(":nope");
            QFAIL("accepted");
        } catch (const ScenarioError& e) {
            QVERIFY2(QString(e.what()).contains("presets are :lab-arm, :paper-sine"), e.what());
        }
        // A preset is a name, never a path into or out of the resources.
        for (const char* spec :
             {":../scenarios/paper-sine", ":./paper-sine", ":paper-sine/", ":paper sine", ":"}) {
            try {
                sa::io::loadScenario(spec);
                QFAIL(spec);
            } catch (const ScenarioError& e) {
                QVERIFY2(QString(e.what()).contains("no such preset"), e.what());
            }
        }
        QVERIFY(sa::io::isPresetName("paper-sine"));
        QVERIFY(!sa::io::isPresetName("../paper-sine"));
    }

    void names() {
        QCOMPARE(sa::io::scenarioName(":paper-sine"), QString("paper-sine"));
        QCOMPARE(sa::io::scenarioName("dir/my.run.json"), QString("my.run"));
    }
};

QTEST_GUILESS_MAIN(TestScenarioIo)
#include "test_scenario_io.moc"
