// The window's command line, read before any window exists: every option that is
// not a number in its range, given twice, unknown, or a stray argument is refused
// with one line in the OPTION = VALUE: RULE form; what is accepted reads back.
#include <QTest>

#include "window/GuiOptions.h"
#include "window/ScriptPlan.h"

using sa::ui::GuiOptions;
using sa::ui::parseGuiOptions;
using sa::ui::planScript;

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
        QTest::newRow("duration 0")
            << QStringList{"--duration", "0"} << "--duration = 0: must be a number in (0, 86400]";
        QTest::newRow("catch-up 0") << QStringList{"--profile-catch-up", "0"}
                                    << "--profile-catch-up = 0: must be a number in [1, 1000]";
        QTest::newRow("catch-up 1.5") << QStringList{"--profile-catch-up", "1.5"}
                                      << "--profile-catch-up = 1.5: must be a whole number";
        QTest::newRow("two profiles")
            << QStringList{"--profile-frames", "5", "--profile-latency", "3"}
            << "--profile-latency = 3: one profile at a time (--profile-frames is given)";
        QTest::newRow("branch in a profile")
            << QStringList{"--run-for", "5", "--branch-at", "3", "--profile-frames", "5"}
            << "--branch-at = 3: a profile runs no branch";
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
        QTest::newRow("compare unknown law")
            << QStringList{"--compare", "smc,pid"}
            << "--compare = smc,pid: must list laws among nftsmc-t2, nftsmc, fsmc, tsmc, ntsmc, "
               "smc, ctc, sta; \"pid\" is none of them";
        QTest::newRow("compare twice") << QStringList{"--compare", "smc,fsmc,smc"}
                                       << "--compare = smc,fsmc,smc: names smc twice";
        QTest::newRow("branch without run-for")
            << QStringList{"--branch-at", "3"}
            << "--branch-at = 3: must come before --run-for, which it needs";
        QTest::newRow("branch after run-for")
            << QStringList{"--run-for", "2", "--branch-at", "3"}
            << "--branch-at = 3: must come before --run-for, which it needs";
        QTest::newRow("branch at nan") << QStringList{"--run-for", "2", "--branch-at", "nan"}
                                       << "--branch-at = nan: must be a number in (0, 86400]";
        QTest::newRow("set without branch")
            << QStringList{"--set", "reaching.k01=10"}
            << "--set = reaching.k01=10: changes a branch: give --branch-at too";
        QTest::newRow("set no field") << QStringList{"--set", "10"}
                                      << "--set = 10: must be FIELD=VALUE, e.g. reaching.k01=10";
        QTest::newRow("set unknown field")
            << QStringList{"--set", "reaching.k99=1"}
            << "--set = reaching.k99=1: reaching.k99 names no numeric field of a scenario";
        QTest::newRow("set a choice")
            << QStringList{"--set", "plant.kind=1"}
            << "--set = plant.kind=1: plant.kind is a choice, not a number";
        QTest::newRow("set out of range")
            << QStringList{"--set", "nftsmc.beta=2.3"}
            << "--set = nftsmc.beta=2.3: nftsmc.beta = 2.3: must lie in (1, 2)";
        // The rules of a scenario file's value, word for word (sim/FieldValue.h).
        const QStringList branch{"--run-for", "1", "--branch-at", "0.5"};
        QTest::newRow("set a fraction of a whole number")
            << branch + QStringList{"--set", "plant.substeps=1.5"}
            << "--set = plant.substeps=1.5: plant.substeps = 1.5: must be a whole number";
        QTest::newRow("set a switch to a number")
            << branch + QStringList{"--set", "uncertainty.scaleLengths=0.5"}
            << "--set = uncertainty.scaleLengths=0.5: uncertainty.scaleLengths is a switch: "
               "must be true or false";
        QTest::newRow("set a field twice")
            << branch + QStringList{"--set", "reaching.k01=10", "--set", "reaching.k01=20"}
            << "--set = reaching.k01=20: reaching.k01 is set twice";
        QTest::newRow("branch with eight runs")
            << QStringList{"--compare",   "nftsmc-t2,nftsmc,fsmc,tsmc,ntsmc,smc,ctc,sta",
                           "--run-for",   "2",
                           "--branch-at", "1"}
            << "--branch-at = 1: --compare gives 8 runs, the most the window holds side by side; "
               "a branch needs room for one more";
        QTest::newRow("set the initial state of a branch")
            << QStringList{"--run-for", "2", "--branch-at", "1", "--set", "initial.dq2=1"}
            << "--set = initial.dq2=1: initial.dq2 acts only from a run's start (at a reset); the "
               "branch goes on from the run's state at --branch-at";
        QTest::newRow("set a plant field of a branch")
            << QStringList{"--run-for", "2", "--branch-at", "1", "--set", "loop.settleWindow=3"}
            << "--set = loop.settleWindow=3: loop.settleWindow acts only from a run's start (at a "
               "reset); the branch goes on from the run's state at --branch-at";
        QTest::newRow("set a branch's end before it")
            << QStringList{"--run-for", "2", "--branch-at", "1", "--set", "loop.duration=0.5"}
            << "--set = loop.duration=0.5: loop.duration must exceed --branch-at = 1 s, where the "
               "branch starts";
        QTest::newRow("screenshot jpg") << QStringList{"--screenshot", "out.jpg"}
                                        << "--screenshot = out.jpg: must end in .png, .svg or .pdf";
        QTest::newRow("screenshot no suffix")
            << QStringList{"--screenshot", "out"}
            << "--screenshot = out: must end in .png, .svg or .pdf";
        // Figures and clips (FigureOptions.cpp).
        QTest::newRow("record avi") << QStringList{"--run-for", "1", "--record", "clip.avi"}
                                    << "--record = clip.avi: must end in .webm, .mp4 or .gif";
        QTest::newRow("record no suffix") << QStringList{"--run-for", "1", "--record", "clip"}
                                          << "--record = clip: must end in .webm, .mp4 or .gif";
        QTest::newRow("record missing folder")
            << QStringList{"--run-for", "1", "--record", "/nonexistent-dir/clip.webm"}
            << "--record = /nonexistent-dir/clip.webm: the folder /nonexistent-dir does not exist";
        QTest::newRow("record trailing slash")
            << QStringList{"--run-for", "1", "--record", "/tmp.webm/"}
            << "--record = /tmp.webm/: must end in .webm, .mp4 or "
               ".gif";
        QTest::newRow("record without run-for")
            << QStringList{"--record", "clip.webm"}
            << "--record = clip.webm: needs --run-for, how long to record";
        QTest::newRow("record area alone") << QStringList{"--record-area", "view"}
                                           << "--record-area = view: goes with --record FILE";
        QTest::newRow("record area word")
            << QStringList{"--run-for", "1", "--record", "c.gif", "--record-area", "arm"}
            << "--record-area = arm: must be window or view";
        QTest::newRow("export size alone")
            << QStringList{"--export-size", "800x600"}
            << "--export-size = 800x600: goes with --export-charts DIR";
        QTest::newRow("export size word")
            << QStringList{"--export-charts", "d", "--export-size", "big"}
            << "--export-size = big: must be WIDTHxHEIGHT in px, or WIDTHxHEIGHTmm, e.g. "
               "1800x1200 or 160x100mm";
        QTest::newRow("export size fractional px")
            << QStringList{"--export-charts", "d", "--export-size", "800.5x600"}
            << "--export-size = 800.5x600: pixels are whole numbers";
        QTest::newRow("export size too large")
            << QStringList{"--export-charts", "d", "--export-size", "30000x600"}
            << "--export-size = 30000x600: each side must lie in [100, 20000] px";
        QTest::newRow("export layout too small")
            << QStringList{"--export-charts", "d", "--export-size", "600x400"}
            << "--export-size = 600x400: 600 × 400 px at 300 dpi is 192 × 128 px of a 96-dpi "
               "screen, too small for a chart's text (at least 320 × 200): more pixels or fewer "
               "dpi";
        QTest::newRow("export dpi") << QStringList{"--export-charts", "d", "--export-dpi", "5000"}
                                    << "--export-dpi = 5000: must be a number in [72, 1200]";
        QTest::newRow("export chart")
            << QStringList{"--export-charts", "d", "--export-chart", "pie"}
            << "--export-chart = pie: must be positions, errors, "
               "torques, sliding, phase or state";
        QTest::newRow("export format")
            << QStringList{"--export-charts", "d", "--export-format", "jpg"}
            << "--export-format = jpg: must list png, svg and pdf, each once, e.g. png,svg";
        QTest::newRow("export format twice")
            << QStringList{"--export-charts", "d", "--export-format", "png,png"}
            << "--export-format = png,png: must list png, svg and pdf, each once, e.g. png,svg";
        QTest::newRow("export range")
            << QStringList{"--export-charts", "d", "--export-range", "all"}
            << "--export-range = all: must be window or run";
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

    void compareAndBranchReadBack() {
        QString error;
        const std::optional<GuiOptions> o = parseGuiOptions(
            {"slidingarm", "--compare", "nftsmc-t2,smc,fsmc", "--run-for", "8", "--branch-at", "3",
             "--set", "reaching.k01=10", "--set", "disturbance.amplitude=2"},
            &error);
        QVERIFY2(o, qPrintable(error));
        QCOMPARE(o->compare.size(), std::size_t(3));
        QVERIFY(o->compare[0] == sa::ControllerKind::NftsmcT2);
        QVERIFY(o->compare[2] == sa::ControllerKind::Fsmc);
        QCOMPARE(o->branchAt, 3.0);
        QCOMPARE(o->sets.size(), std::size_t(2));
        QCOMPARE(o->sets[0].first, std::string("reaching.k01"));
        QCOMPARE(o->sets[1].second, 2.0);
    }

    void figuresAndClipsReadBack() {
        QString error;
        std::optional<GuiOptions> o = parseGuiOptions(
            {"slidingarm", "--run-for", "2", "--record", "clip.gif", "--record-area", "view",
             "--export-charts", "figs", "--export-size", "160x100mm", "--export-dpi", "254",
             "--export-chart", "phase", "--export-format", "svg,png,pdf", "--export-range", "run"},
            &error);
        QVERIFY2(o, qPrintable(error));
        QCOMPARE(o->record, "clip.gif");
        QVERIFY(o->recordView);
        QCOMPARE(o->exportCharts, "figs");
        QCOMPARE(o->exportPixels, QSize(1600, 1000));  // 160 mm at 254 dpi = 10 px per mm
        QCOMPARE(o->exportDpi, 254.0);
        QCOMPARE(o->exportChart, "phase");
        QVERIFY(o->exportPng && o->exportSvg && o->exportPdf && o->exportWholeRun);
        QVERIFY(o->scripted());
        o = parseGuiOptions({"slidingarm", "--export-charts", "figs"}, &error);
        QVERIFY2(o, qPrintable(error));
        QCOMPARE(o->exportPixels, QSize(1800, 1200));
        QCOMPARE(o->exportDpi, 300.0);
        QVERIFY(o->exportPng && !o->exportSvg && !o->exportPdf && !o->exportWholeRun);
        QVERIFY(o->record.isEmpty() && !o->recordView);
    }

    // A profile after --run-for: the window runs there first, then the profile starts.
    void catchUpProfileAfterRunFor() {
        QString error;
        const std::optional<GuiOptions> o =
            parseGuiOptions({"slidingarm", "--run-for", "60", "--profile-catch-up", "7",
                             "--compare", "smc,ctc", "--duration", "120"},
                            &error);
        QVERIFY2(o, qPrintable(error));
        QCOMPARE(o->duration, 120.0);
        QCOMPARE(o->catchUpCount, 7);
        QCOMPARE(o->runFor, 60.0);
        QVERIFY(o->profiling());
        QVERIFY(o->scripted());
        QVERIFY(!parseGuiOptions({"slidingarm", "--run-for", "3"}, &error)->profiling());
    }

    // The stops of a scripted run on the control grid: the nearest step, half-way the
    // later one, a note for each time off the grid; a branch its step cannot hold refused.
    void stopsOnTheControlGrid() {
        sa::Scenario s;
        s.loop.rate = 1000.0;
        s.loop.duration = 20.0;
        GuiOptions o;
        o.runFor = 0.5004;
        o.branchAt = 0.2005;
        QString error;
        std::optional<sa::ui::ScriptPlan> plan = planScript(o, s, s, &error);
        QVERIFY2(plan, qPrintable(error));
        QCOMPARE(plan->runSteps, 500L);
        QCOMPARE(plan->branchStep, 201L);
        QCOMPARE(plan->branchAt(), 201 * 0.001);
        QCOMPARE(plan->notes,
                 (QStringList{"--run-for = 0.5004 s is not on the control grid (1000 Hz); runs to "
                              "the nearest step, t = 0.5 s",
                              "--branch-at = 0.2005 s is not on the control grid (1000 Hz); "
                              "branches at the nearest step, t = 0.201 s"}));
        o.runFor = 0.5;
        o.branchAt = 0.25;
        plan = planScript(o, s, s, &error);
        QVERIFY2(plan, qPrintable(error));
        QVERIFY(plan->notes.isEmpty());
        o.branchAt = -1.0;  // no branch
        QCOMPARE(planScript(o, s, s, &error)->branchStep, -1L);

        // A duration past --branch-at that still ends on its step.
        o.branchAt = 0.2;
        sa::Scenario branched = s;
        branched.loop.duration = 0.2004;
        QVERIFY(!planScript(o, s, branched, &error));
        QCOMPARE(error,
                 "--set = loop.duration=0.2004: loop.duration must exceed --branch-at = "
                 "0.2 s, where the branch starts; at 1000 Hz both come to step 200");
        // At 3 Hz, 0.5 s is 1.5 periods: the second step, t = 2/3 s, before --run-for's third.
        s.loop.rate = 3.0;
        o.runFor = 1.0;
        o.branchAt = 0.5;
        plan = planScript(o, s, s, &error);
        QVERIFY2(plan, qPrintable(error));
        QCOMPARE(plan->branchStep, 2L);
        QCOMPARE(plan->runSteps, 3L);
        QCOMPARE(plan->notes.size(), 1);
        o.branchAt = 0.9;  // rounds to --run-for's step
        QVERIFY(!planScript(o, s, s, &error));
        QCOMPARE(error,
                 "--branch-at = 0.9: must come before --run-for, which ends at t = 1 s; at "
                 "3 Hz the nearest step to it is t = 1 s");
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
