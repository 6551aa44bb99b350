// Help > Lessons: what each lesson's text promises holds in the simulation, and opening one
// sets the window up with its runs and its paragraph.
#include <QAction>
#include <QDir>
#include <QDockWidget>
#include <QMenu>
#include <QPushButton>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTest>

#include "WindowTest.h"
#include "settings/ControlPanel.h"
#include "sim/Simulation.h"
#include "tools/LessonPanel.h"
#include "tools/Lessons.h"
#include "window/MainWindow.h"

using namespace sa;
using sa::ui::Lesson;
using sa::ui::MainWindow;

namespace {

// Each run of the lesson, run to its end on the lesson's own scenario (its plant, 20 s).
std::vector<std::array<JointMetrics, 2>> runLesson(
    const QString& key, const std::function<void(Scenario&)>& also = {}) {
    const Lesson* l = ui::findLesson(key);
    if (!l) qFatal("no lesson %s", qPrintable(key));
    std::vector<std::array<JointMetrics, 2>> out;
    for (Scenario s : ui::lessonScenarios(*l)) {
        if (also) also(s);
        Simulation sim(s, 0);
        if (sim.runToEnd() != RunStatus::Finished) qFatal("a run of %s diverged", qPrintable(key));
        out.push_back(sim.metrics().joints());
    }
    return out;
}

double late(const std::array<JointMetrics, 2>& m, int j) {
    return m[std::size_t(j)].maxErrorAfter.value();
}

}  // namespace

class TestLessons : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { test::useTestPaths(); }

    void sevenLessonsEachWithRunsAndText() {
        QCOMPARE(ui::lessons().size(), std::size_t(7));
        for (const Lesson& l : ui::lessons()) {
            QVERIFY2(!l.runs.empty() && l.runs.size() <= 8, qPrintable(l.key));
            QVERIFY2(l.text.contains("Look at") && l.text.contains("Then change"),
                     qPrintable(l.key));
            for (const Scenario& s : ui::lessonScenarios(l)) validate(s);  // throws if not
        }
    }

    // sat, then sign: sign chatters hundreds of times more and holds a smaller late error;
    // at 200 Hz sign's late error grows several times.
    void chatteringAsTheLessonSays() {
        const auto m = runLesson("chattering");
        for (int j = 0; j < 2; ++j) {
            QVERIFY(m[1][std::size_t(j)].chattering > 100.0 * m[0][std::size_t(j)].chattering);
            QVERIFY(late(m[1], j) < late(m[0], j));
        }
        const auto slow = runLesson("chattering", [](Scenario& s) { s.loop.rate = 200.0; });
        for (int j = 0; j < 2; ++j) QVERIFY(late(slow[1], j) > 3.0 * late(m[1], j));
    }

    // φ = 0.001, 0.01, 0.1: the late error grows with φ, the chattering falls, and at
    // φ = 0.1 the late error is about half of φ.
    void theBoundaryLayerAsTheLessonSays() {
        const auto m = runLesson("boundary-layer");
        for (int j = 0; j < 2; ++j) {
            const auto J = std::size_t(j);
            QVERIFY(late(m[0], j) < late(m[1], j) && late(m[1], j) < late(m[2], j));
            QVERIFY(m[0][J].chattering > m[1][J].chattering);
            QVERIFY(m[1][J].chattering > m[2][J].chattering);
            QVERIFY(late(m[2], j) > 0.3 * 0.1 && late(m[2], j) < 0.7 * 0.1);
        }
        // The text points at the band ±φ: the selected run's is the widest, 0.1 rad.
        const Lesson& l = *ui::findLesson("boundary-layer");
        QCOMPARE(ui::lessonScenarios(l).at(l.selected).control.controller.boundaryLayer, 0.1);
    }

    // The exact-model run tracks joint 2 better than the fuzzy-model run.
    void theFuzzyModelAsTheLessonSays() {
        const auto m = runLesson("fuzzy-model");
        QVERIFY(m[0][1].rmsError < m[1][1].rmsError);
    }

    // At −30 % the NFTSMC's late error is more than ten times the others'; a₀ = 6 brings it
    // back to within twice the exact arm's.
    void robustnessAsTheLessonSays() {
        const auto m = runLesson("robustness");
        for (int j = 0; j < 2; ++j)
            for (std::size_t other : {1u, 2u, 3u})
                QVERIFY(late(m[0], j) > 10.0 * late(m[other], j));
        const auto wider =
            runLesson("robustness", [](Scenario& s) { s.control.reaching.a0 = 6.0; });
        for (int j = 0; j < 2; ++j) QVERIFY(late(wider[0], j) < 2.0 * late(m[1], j));
    }

    // With sign, the NFTSMC's late error is a few (> 2) times smaller than the SMC's, and the
    // SMC settles sooner with a larger peak torque.
    void finiteTimeAsTheLessonSays() {
        const auto m = runLesson("finite-time");
        for (int j = 0; j < 2; ++j) {
            const auto J = std::size_t(j);
            QVERIFY(2.0 * late(m[0], j) < late(m[1], j));
            QVERIFY(m[1][J].settlingTime.value() < m[0][J].settlingTime.value());
            QVERIFY(m[1][J].maxTorque > m[0][J].maxTorque);
        }
    }

    // With 1 mrad of encoder noise and differenced rates every law chatters thousands of
    // times more than with an ideal sensor; the NFTSMC, which tracks like the SMC without
    // noise, keeps more than twice its late error with it; a 50 Hz velocity filter cuts
    // the NFTSMC's late error more than five times and its chattering more than twice.
    void noiseAsTheLessonSays() {
        const auto m = runLesson("noise");
        for (int j = 0; j < 2; ++j) {
            const auto J = std::size_t(j);
            QVERIFY(m[1][J].chattering > 1000.0 * m[0][J].chattering);
            QVERIFY(late(m[1], j) > 2.0 * late(m[2], j));
        }
        const auto ideal = runLesson("noise", [](Scenario& s) {
            s.sensor = {};
            s.control.controller.kind = ControllerKind::Smc;
        });
        for (int j = 0; j < 2; ++j) QVERIFY(late(m[0], j) < 1.15 * late(ideal[0], j));
        const auto filtered = runLesson("noise", [](Scenario& s) {
            if (s.sensor.noise > 0.0) s.sensor.velocity = VelocitySource::Filtered;
        });
        QCOMPARE(ui::lessonScenarios(*ui::findLesson("noise"))[1].sensor.velocityCutoff, 50.0);
        for (int j = 0; j < 2; ++j) {
            const auto J = std::size_t(j);
            QVERIFY(5.0 * late(filtered[1], j) < late(m[1], j));
            QVERIFY(2.0 * filtered[1][J].chattering < m[1][J].chattering);
        }
    }

    // A 30 ms drive lag smooths the sign law's applied torque (chattering index below a
    // twentieth) and multiplies its late error more than five times; the sat law's late
    // error moves by less than half again; 50 ms more than doubles the lagged sign's again.
    void actuatorLagAsTheLessonSays() {
        const auto m = runLesson("actuator-lag");
        for (int j = 0; j < 2; ++j) {
            const auto J = std::size_t(j);
            QVERIFY(20.0 * m[1][J].chattering < m[0][J].chattering);
            QVERIFY(late(m[1], j) > 5.0 * late(m[0], j));
            QVERIFY(late(m[3], j) < 1.5 * late(m[2], j));
            QVERIFY(late(m[3], j) > late(m[1], j));
        }
        const auto slower = runLesson("actuator-lag", [](Scenario& s) {
            if (s.actuator.timeConstant > 0.0) s.actuator.timeConstant = 0.05;
        });
        for (int j = 0; j < 2; ++j) QVERIFY(late(slower[1], j) > 2.0 * late(m[1], j));
    }

    void openingALessonSetsTheWindowUp() {
        QTest::failOnWarning(QRegularExpression(".*"));
        MainWindow w(false);
        auto* menu = w.findChild<QMenu*>("lessonsMenu");
        QVERIFY(menu);
        QCOMPARE(menu->actions().size(), int(ui::lessons().size()));
        menu->actions().at(3)->trigger();  // robustness: four runs
        const std::vector<Scenario> expected = ui::lessonScenarios(ui::lessons()[3]);
        QTRY_COMPARE(w.runs().size(), expected.size());
        for (std::size_t i = 0; i < expected.size(); ++i)
            QTRY_VERIFY(w.runs().runs()[i].applied == expected[i]);
        QVERIFY(w.worker().running());
        // Each run is named by what differs from the lesson's preset, in the parameter
        // tables' symbols and units.
        QCOMPARE(w.runs().runs()[0].name, QString("nftsmc-t2, Δ = −30 %"));
        QCOMPARE(w.runs().runs()[1].name, QString("nftsmc-t2, Δ = 0 %"));  // the preset's 10 %
        QCOMPARE(w.runs().runs()[3].name, QString("smc, Δ = −30 %"));
        QVERIFY(w.lessonPanel());
        QVERIFY(w.lessonPanel()->text().contains("Robustness to uncertainty"));
        // Next opens the fifth, whose two runs replace the four.
        auto* next = w.lessonPanel()->findChild<QPushButton*>("lessonNext");
        QVERIFY(next);
        next->click();
        QTRY_COMPARE(w.runs().size(), std::size_t(2));
        QCOMPARE(w.lessonPanel()->index(), 4);
        QVERIFY(next->isEnabled());
        QTRY_VERIFY(w.runs().runs()[0].applied.initial.q1 == 1.2);
        // What both runs share (the initial error, the sign function) names neither.
        QTRY_COMPARE(w.runs().runs()[0].name, QString("nftsmc"));
        QCOMPARE(w.runs().runs()[1].name, QString("smc"));
        // The last lesson has no next one.
        menu->actions().back()->trigger();
        QTRY_COMPARE(w.runs().size(), ui::lessons().back().runs.size());
        QCOMPARE(w.lessonPanel()->index(), int(ui::lessons().size()) - 1);
        QVERIFY(!next->isEnabled());
    }

    // The fuzzy-model lesson points at the type-2 fuzzy model's view: its nftsmc-t2 run
    // is selected once the runs are in, so the panel edits it and the view shows.
    void aLessonSelectsTheRunItsTextPointsAt() {
        QTest::failOnWarning(QRegularExpression(".*"));
        MainWindow w(false);
        const auto& lessons = ui::lessons();
        const auto k =
            std::size_t(std::find_if(lessons.begin(), lessons.end(),
                                     [](const Lesson& l) { return l.key == "fuzzy-model"; }) -
                        lessons.begin());
        QCOMPARE(lessons[k].selected, std::size_t(1));
        w.openLesson(int(k));
        QTRY_COMPARE(w.runs().size(), std::size_t(2));
        QTRY_COMPARE(w.runs().selectedId(), w.runs().runs()[1].id);
        QVERIFY(w.runs().selected()->applied.control.controller.kind == ControllerKind::NftsmcT2);
        QCOMPARE(w.controls().editedRun(), std::optional<int>(w.runs().runs()[1].id));
        QVERIFY(w.controls().usesFuzzyModel());
        auto* fuzzy = w.findChild<QDockWidget*>("fuzzyDock");
        QVERIFY(fuzzy && !fuzzy->isHidden());
    }

    // A lesson pauses when its time window is first full, the moment its text describes,
    // with Run still open (not at the run's end); Run goes on past it.
    void aLessonPausesWhereItsTextLooks() {
        QTest::failOnWarning(QRegularExpression(".*"));
        MainWindow w(false);
        w.openLesson(4);  // finite time: a 3 s window
        const double pause = ui::lessons()[4].timeWindow;
        QCOMPARE(pause, 3.0);
        QTRY_VERIFY_WITH_TIMEOUT(w.simTime() > 1.0, 10000);
        QTRY_VERIFY_WITH_TIMEOUT(!w.worker().running(), 10000);
        QTest::qWait(100);
        QVERIFY(std::abs(w.simTime() - pause) < 0.01);
        QVERIFY(w.runStatus() == RunStatus::Running);  // Run is not greyed
        QVERIFY(w.statusBar()->currentMessage().contains("Run (Space) goes on"));
        w.setRunning(true);
        QVERIFY(!w.statusBar()->currentMessage().contains("paused"));  // no longer true
        QTRY_VERIFY_WITH_TIMEOUT(w.simTime() > pause + 0.2, 10000);
        QVERIFY(w.worker().running());
    }
};

QTEST_MAIN(TestLessons)
#include "test_lessons.moc"
