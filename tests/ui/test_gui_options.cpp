// The window's command line, read before any window exists: every option that is
// not a number in its range, given twice, unknown, or a stray argument is refused
// with one line in the OPTION = VALUE: RULE form; what is accepted reads back.
#include <QTest>

#include "GuiOptions.h"

using sa::ui::GuiOptions;
using sa::ui::parseGuiOptions;

class TestGuiOptions : public QObject {
    Q_OBJECT
  private slots:
    void refused_data() {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("message");
        QTest::newRow("run-for inf")
            << QStringList{"--run-for", "inf"} << "--run-for = inf: must be a number in (0, 86400]";
        QTest::newRow("run-for 1e308") << QStringList{"--run-for", "1e308"}
                                       << "--run-for = 1e308: must be a number in (0, 86400]";
        QTest::newRow("run-for nan")
            << QStringList{"--run-for", "nan"} << "--run-for = nan: must be a number in (0, 86400]";
        QTest::newRow("run-for 0")
            << QStringList{"--run-for", "0"} << "--run-for = 0: must be a number in (0, 86400]";
        QTest::newRow("speed nan")
            << QStringList{"--speed", "nan"} << "--speed = nan: must be 0 or lie in [0.1, 10]";
        QTest::newRow("speed inf")
            << QStringList{"--speed", "inf"} << "--speed = inf: must be 0 or lie in [0.1, 10]";
        QTest::newRow("speed 0.05")
            << QStringList{"--speed", "0.05"} << "--speed = 0.05: must be 0 or lie in [0.1, 10]";
        QTest::newRow("latency abc") << QStringList{"--profile-latency", "abc"}
                                     << "--profile-latency = abc: must be a number in [1, 100000]";
        QTest::newRow("latency -5") << QStringList{"--profile-latency", "-5"}
                                    << "--profile-latency = -5: must be a number in [1, 100000]";
        QTest::newRow("latency 2.5") << QStringList{"--profile-latency", "2.5"}
                                     << "--profile-latency = 2.5: must be a whole number";
        QTest::newRow("frames inf") << QStringList{"--profile-frames", "inf"}
                                    << "--profile-frames = inf: must be a number in (0, 3600]";
        QTest::newRow("time window 0.1") << QStringList{"--time-window", "0.1"}
                                         << "--time-window = 0.1: must be a number in [0.5, 60]";
        QTest::newRow("twice") << QStringList{"--run-for", "1", "--run-for", "2"}
                               << "--run-for = 2: given more than once";
        QTest::newRow("empty scenario")
            << QStringList{"--scenario", ""} << "--scenario = \"\": must not be empty";
        QTest::newRow("spaced value")
            << QStringList{"--speed", " 20"} << "--speed = \" 20\": must be 0 or lie in [0.1, 10]";
        QTest::newRow("size word") << QStringList{"--size", "big"}
                                   << "--size = big: must be WIDTHxHEIGHT with 320 <= WIDTH <= "
                                      "7680 and 240 <= HEIGHT <= 4320";
        QTest::newRow("size too small") << QStringList{"--size", "100x100"}
                                        << "--size = 100x100: must be WIDTHxHEIGHT with 320 <= "
                                           "WIDTH <= 7680 and 240 <= HEIGHT <= 4320";
        QTest::newRow("unknown option")
            << QStringList{"--bogus"} << "Unknown option 'bogus'. (see slidingarm gui --help)";
        QTest::newRow("stray argument")
            << QStringList{"paper-sine.json"}
            << "argument = paper-sine.json: gui takes no arguments; a scenario is given with "
               "--scenario";
    }
    void refused() {
        QFETCH(QStringList, args);
        QFETCH(QString, message);
        QString error;
        const std::optional<GuiOptions> o =
            parseGuiOptions(QStringList{"slidingarm"} + args, &error);
        QVERIFY(!o);
        QCOMPARE(error, message);
    }

    void acceptedValuesReadBack() {
        QString error;
        const std::optional<GuiOptions> o = parseGuiOptions(
            {"slidingarm", "--run-for", "86400", "--speed", "0", "--time-window", "0.5",
             "--profile-latency", "3", "--scenario", ":paper-sine", "--size", "1600x960"},
            &error);
        QVERIFY2(o, qPrintable(error));
        QCOMPARE(o->runFor, 86400.0);
        QCOMPARE(o->speed, 0.0);
        QCOMPARE(o->timeWindow, 0.5);
        QCOMPARE(o->latencyCount, 3);
        QCOMPARE(o->scenario, ":paper-sine");
        QCOMPARE(o->size, QSize(1600, 960));
        QVERIFY(o->scripted());
        QVERIFY(!o->usesSavedSettings());
    }

    // Only a plain interactive start reads and writes the saved settings.
    void savedSettingsOnlyWhenInteractive() {
        QString error;
        QVERIFY(parseGuiOptions({"slidingarm"}, &error)->usesSavedSettings());
        QVERIFY(parseGuiOptions({"slidingarm", "--scenario", ":paper-sine"}, &error)
                    ->usesSavedSettings());
        QVERIFY(!parseGuiOptions({"slidingarm", "--fresh"}, &error)->usesSavedSettings());
        QVERIFY(!parseGuiOptions({"slidingarm", "--quit"}, &error)->usesSavedSettings());
        QVERIFY(
            !parseGuiOptions({"slidingarm", "--screenshot", "a.png"}, &error)->usesSavedSettings());
    }
};

QTEST_GUILESS_MAIN(TestGuiOptions)
#include "test_gui_options.moc"
